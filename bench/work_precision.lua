-- bench/work_precision.lua: the work-precision diagram of case 1 (or case N):
-- time per run (sparse output, median of reps x batches) and RHS evaluations
-- against max |dx| (in, 1 ms samples vs BDF at rtol 1e-11), for BDF and Adams
-- over rtol 1e-3..1e-10, RK4 over dt 4e-3..2.5e-5 and erk (pairs bs3, dp5) over
-- rtol 1e-2..1e-9; then, for each accuracy from 1e-2 to 1e-5 in, the cheapest
-- setting of each method that reaches it. Writes CSV (and a PNG when gnuplot is
-- there). Measures, never asserts.
--   hydlua bench/work_precision.lua [out/work_precision.csv] [reps=20] [batches=3] [case=1]
package.path = (arg and arg[0] and arg[0]:match("^(.*)/[^/]*$") or "bench") .. "/?.lua;" .. package.path
local hyd = require("hyd")
local B = require("common")
local path = arg and arg[1] or "out/work_precision.csv"
local reps, batches = tonumber(arg and arg[2]) or 20, tonumber(arg and arg[3]) or 3
local c = B.cases[tonumber(arg and arg[4]) or 1]

local sweeps = {
  bdf = { 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10 },
  adams = { 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10 },
  rk4 = { 4e-3, 2e-3, 1.5e-3, 1.25e-3, 1e-3, 5e-4, 2.5e-4, 1e-4, 5e-5, 2.5e-5 },
  erk_bs3 = { 1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9 },
  erk_dp5 = { 1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9 },
}
local methods = { "bdf", "adams", "rk4", "erk_bs3", "erk_dp5" }
local results = {}
local sys = hyd.system(hyd.presets.tm101644())
local ref = B.reference(sys, c)
local dir = path:match("^(.*)/[^/]*$")
if dir then hyd.core.mkdir_p(dir) end
-- Written at the end by the one writer (atomic, as every file hydlua writes).
local lines = { "method,setting,time_ms,time_min_ms,time_max_ms,rhs_evals,steps,jac_evals,events,status,max_dx_in\n" }
print(string.format("%-8s %-8s %9s %9s %9s %7s %6s %5s %9s", "method", "setting", "median ms",
  "min ms", "max ms", "rhs", "steps", "jac", "max|dx|"))
for _, method in ipairs(methods) do
  for _, v in ipairs(sweeps[method]) do
    local solver = B.solver(method, v)
    local dense = sys:simulate{ command = c.command, t_end = c.t_end, output_dt = 1e-3, solver = solver }
    local dx = dense.status == "ok" and B.maxdx(dense, ref) or 0 / 0
    local run, med, lo, hi = B.time(sys, { command = c.command, t_end = c.t_end,
      output_dt = c.t_end, solver = solver }, reps, batches)
    local st = run.stats
    results[#results + 1] = { method = method, v = v, med = med, dx = dx, ok = run.status == "ok" }
    lines[#lines + 1] = string.format("%s,%g,%.5f,%.5f,%.5f,%d,%d,%d,%d,%s,%.6e\n", method, v, med, lo, hi,
      st.rhs_evals, st.steps, st.jac_evals, st.events, run.status, dx)
    print(string.format("%-8s %-8g %9.4f %9.4f %9.4f %7d %6d %5d %9.2e", method, v, med, lo, hi,
      st.rhs_evals, st.steps, st.jac_evals, dx))
  end
end
-- The cheapest setting of each method at each accuracy (max |dx| <= target).
print(string.format("\n%-9s %s", "max|dx|", "cheapest per method: median ms (setting)"))
for _, target in ipairs { 1e-2, 1e-3, 1e-4, 1e-5 } do
  local cells, best = {}, nil
  for _, method in ipairs(methods) do
    local pick
    for _, r in ipairs(results) do
      if r.method == method and r.ok and r.dx <= target and (not pick or r.med < pick.med) then pick = r end
    end
    cells[#cells + 1] = pick and string.format("%s %.4f (%g)", method, pick.med, pick.v)
      or (method .. " -")
    if pick and (not best or pick.med < best.med) then best = pick end
  end
  print(string.format("%-9g %s; cheapest: %s", target, table.concat(cells, ", "),
    best and best.method or "none"))
end
assert(hyd.core.write_file(path, table.concat(lines)))
print("wrote " .. path)
local png = path:gsub("%.csv$", "") .. ".png"
local gp = io.popen("gnuplot 2>/dev/null", "w")
if gp then
  gp:write(string.format([[
set terminal pngcairo size 900,600
set output '%s'
set datafile separator ','
set logscale xy
set xlabel 'max |dx| (in) vs BDF rtol 1e-11'
set ylabel 'time per run (ms)'
set grid
plot '< grep ^bdf %s' using 11:3 with linespoints title 'BDF', \
  '< grep ^adams %s' using 11:3 with linespoints title 'Adams', \
  '< grep ^rk4 %s' using 11:3 with linespoints title 'RK4', \
  '< grep ^erk_bs3 %s' using 11:3 with linespoints title 'erk bs3', \
  '< grep ^erk_dp5 %s' using 11:3 with linespoints title 'erk dp5'
]], png, path, path, path, path, path))
  gp:close()
end
