-- bench/sweep.lua: runs per second of hyd.sweep for N case-1 runs (TM-101644
-- case 1, default preset, 1 ms output) with each worker count, and the speed-up
-- over one worker. Also the same runs one by one with sys:simulate, for the
-- overhead of the sweep itself. Measures, never asserts. Wall clock (core.clock):
-- os.clock is CPU time summed over threads.
--   hydlua bench/sweep.lua [runs=1000] [workers=1,2] [repeats=3]
local hyd = require("hyd")
local sweep = require("hyd.sweep")
local core = hyd.core

local n = tonumber(arg and arg[1]) or 1000
local counts = {}
for w in ((arg and arg[2]) or "1,2"):gmatch("[^,]+") do counts[#counts + 1] = math.tointeger(tonumber(w)) end
local repeats = tonumber(arg and arg[3]) or 3

local case = hyd.presets.tm101644_cases()[1]
local p = hyd.presets.tm101644()
-- N runs of case 1 itself: the "varied" value is the preset's own bandwidth.
local same = {}
for i = 1, n do same[i] = p.valve.bandwidth_hz end
local outputs = { xg_max = "max:xg", xg_min = "min:xg", res = "ptp:xg:0.8:1", x_end = "final:x" }

-- The fastest of `repeats` calls (the machine may be shared) and its result.
-- Also the CPU time of that call (os.clock: this process, all threads), whose
-- ratio to the wall time is the number of cores the call kept busy.
local function best(f)
  local t, r, cpu = math.huge, nil, nil
  for _ = 1, repeats do
    local t0, c0 = core.clock(), os.clock()
    local res = f()
    local dt, dc = core.clock() - t0, os.clock() - c0
    if dt < t then t, r, cpu = dt, res, dc end
  end
  return t, r, cpu
end

local la = io.open("/proc/loadavg")
local load = la and la:read("l"):match("^(%S+)") or "?"
if la then la:close() end
print(string.format("load average %s at the start (other processes share the CPUs)", load))
print(string.format("hyd.sweep: %d case-1 runs (t_end %g s, output_dt 1 ms), %d CPU(s) online, best of %d",
  n, case.t_end, core.cpu_count(), repeats))
local t_one, _, c_one = best(function()
  local sys = hyd.system(p)
  for _ = 1, n do sys:simulate{ command = case.command, t_end = case.t_end, output_dt = 1e-3 } end
end)
print(string.format("  %-22s %8.3f s  %8.1f runs/s  cores busy %.2f", "sys:simulate loop", t_one,
  n / t_one, c_one / t_one))

local base
for _, w in ipairs(counts) do
  local t, st, cpu = best(function()
    return sweep{ params = p, vary = { ["valve.bandwidth_hz"] = same }, command = case.command,
                  t_end = case.t_end, output_dt = 1e-3, outputs = outputs, workers = w, progress = false }
  end)
  assert(st.failed == 0, "runs failed")
  base = base or n / t
  print(string.format("  %-22s %8.3f s  %8.1f runs/s  cores busy %.2f  x%.2f vs %d worker(s)"
    .. "  (C pool %.3f s, Lua %.3f s)", string.format("sweep, %d worker(s)", st.workers), t, n / t,
    cpu / t, (n / t) / base, counts[1], st.elapsed, t - st.elapsed))
end
