-- bench/cases.lua: in-process cost of sys:simulate for the paper's three cases,
-- per method at its default-like setting. Measures, never asserts: median/min/max
-- over batches, the solver's counts, and max |dx| (in) against a tight-tolerance
-- BDF run (rtol 1e-11) sampled every 1 ms (for "ends" output, |dx| is that of
-- the same program with 1 ms output: the samples do not change the solution).
--   hydlua bench/cases.lua [reps=20] [batches=5] [methods=bdf,adams,rk4]
package.path = (arg and arg[0] and arg[0]:match("^(.*)/[^/]*$") or "bench") .. "/?.lua;" .. package.path
local hyd = require("hyd")
local B = require("common")
local reps, batches = tonumber(arg and arg[1]) or 20, tonumber(arg and arg[2]) or 5
local methods = {}
for m in ((arg and arg[3]) or "bdf,adams,rk4"):gmatch("[^,]+") do methods[#methods + 1] = m end
local setting = { bdf = 1e-6, adams = 1e-6, rk4 = 1e-3 }

local sys = hyd.system(hyd.presets.tm101644())
print(string.format("%-6s %-6s %-8s %-6s %9s %9s %9s %6s %6s %5s %6s %9s", "case", "method",
  "setting", "output", "median ms", "min ms", "max ms", "steps", "rhs", "jac", "events", "max|dx|"))
for _, c in ipairs(B.cases) do
  local ref = B.reference(sys, c)
  for _, method in ipairs(methods) do
    local dx
    for _, dt in ipairs { 1e-3, c.t_end } do
      local opts = { command = c.command, t_end = c.t_end, output_dt = dt,
                     solver = B.solver(method, setting[method]) }
      local run, med, lo, hi = B.time(sys, opts, reps, batches)
      if dt < c.t_end then dx = B.maxdx(run, ref) end
      local st = run.stats
      print(string.format("%-6s %-6s %-8g %-6s %9.3f %9.3f %9.3f %6d %6d %5d %6d %9.2e", c.name,
        method, setting[method], dt == c.t_end and "ends" or "1 ms", med, lo, hi, st.steps,
        st.rhs_evals, st.jac_evals, st.events, dx))
    end
  end
end
