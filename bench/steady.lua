-- bench/steady.lua: BDF runs of the paper's three cases on the Table I preset, each
-- run timed alone after a full collectgarbage() (outside the timing), so no run
-- pays for the garbage of the ones before: a loop that drops its runs (bench/ab.sh's
-- does) lets an older build's dead rows pile up, which inflates its times. Output at
-- the end of the run only ("ends") and every 1 ms. Measures, never asserts: the
-- median and min over N runs, and the solver's counts. Runs with any build's hydlua
-- (it uses only hyd.system, sys:simulate and hyd.presets.tm101644_cases), so two
-- builds compare run for run:
--   for b in BUILD_A BUILD_B; do $b/hydlua bench/steady.lua [N=400]; done
local hyd = require("hyd")
local n = tonumber(arg and arg[1]) or 400
local sys = hyd.system(hyd.presets.tm101644())
print(string.format("%-6s %-6s %10s %10s %6s %6s", "case", "output", "median ms", "min ms", "steps", "rhs"))
for i, c in ipairs(hyd.presets.tm101644_cases()) do
  for _, out in ipairs { "ends", "1ms" } do
    local opts = { command = c.command, t_end = c.t_end, output_dt = out == "ends" and c.t_end or 1e-3 }
    local times, run = {}, nil
    for k = 1, n do
      collectgarbage()   -- every run before the last one is garbage by now
      local t0 = os.clock()
      local r = sys:simulate(opts)
      times[k] = (os.clock() - t0) * 1e3
      run = r
    end
    assert(run.status == "ok", run.message)
    table.sort(times)
    local st = run.stats or {}
    print(string.format("case%-2d %-6s %10.3f %10.3f %6s %6s", i, out, times[(n + 1) // 2], times[1],
      tostring(st.steps or "-"), tostring(st.rhs_evals or st.nfe or "-")))
  end
end
