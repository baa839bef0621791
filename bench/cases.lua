-- bench/cases.lua: in-process cost of sys:simulate for the paper's three cases.
-- Measures, never asserts: median/min/max over batches, and the solver's counts.
--   hydlua bench/cases.lua [reps=20] [batches=5]
local hyd = require("hyd")
local S = hyd.signal
local reps, batches = tonumber(arg and arg[1]) or 20, tonumber(arg and arg[2]) or 5

local cases = {
  { "case1", 0.3 * (S.step(0.2) - S.step(0.7)), 1.0 },
  { "case2", 1.5 * (S.ramp(0.2) - S.ramp(0.4) - S.ramp(0.6) + S.ramp(0.8)), 1.0 },
  { "case3", 0.6 * (S.ramp(0.1) - S.ramp(0.6) - S.ramp(0.7) + S.ramp(1.2)), 1.5 },
}

local function median(t)
  table.sort(t)
  local n = #t
  return n % 2 == 1 and t[(n + 1) // 2] or (t[n // 2] + t[n // 2 + 1]) / 2
end

local sys = hyd.system(hyd.presets.tm101644())
print(string.format("%-6s %-9s %10s %10s %10s %7s %7s %6s %6s", "case", "output", "median ms",
  "min ms", "max ms", "steps", "rhs", "jac", "events"))
for _, c in ipairs(cases) do
  for _, dt in ipairs { 1e-3, c[3] } do
    local times, run = {}, nil
    for _ = 1, batches do
      for _ = 1, reps do
        local t0 = os.clock()
        run = sys:simulate{ command = c[2], t_end = c[3], output_dt = dt }
        times[#times + 1] = (os.clock() - t0) * 1e3
      end
    end
    local st = run.stats
    local sorted = { table.unpack(times) }
    print(string.format("%-6s %-9s %10.3f %10.3f %10.3f %7d %7d %6d %6d", c[1],
      dt == c[3] and "ends" or "1 ms", median(sorted), sorted[1], sorted[#sorted],
      st.steps, st.rhs_evals, st.jac_evals, st.events))
  end
end
