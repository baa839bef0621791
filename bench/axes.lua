-- bench/axes.lua: the cost of several axes on one supply. The paper's case 1 on the
-- paper's system (one axis, a set without axes) against the same axis six times on
-- one accumulator (a set with axes, lua/hyd/axes.lua), every axis given case 1's
-- command; BDF and RK4. Measures, never asserts: median/min/max over batches of
-- in-process runs, the solver's counts, the ratio of the medians (issue 15's goal:
-- 6 axes in at most 8x the time of one) and the largest |x| difference between an
-- axis of the six and the single axis (they draw six times the oil, so the
-- accumulator sags further: not 0). Say the machine's load (uptime) with the numbers.
--   hydlua bench/axes.lua [reps=10] [batches=5] [naxes=6] [methods=bdf,rk4]
package.path = (arg and arg[0] and arg[0]:match("^(.*)/[^/]*$") or "bench") .. "/?.lua;" .. package.path
local hyd = require("hyd")
local B = require("common")
local reps, batches = tonumber(arg and arg[1]) or 10, tonumber(arg and arg[2]) or 5
local naxes = tonumber(arg and arg[3]) or 6
local methods = {}
for m in ((arg and arg[4]) or "bdf,rk4"):gmatch("[^,]+") do methods[#methods + 1] = m end
local setting = { bdf = 1e-6, adams = 1e-6, rk4 = 1e-4, erk_bs3 = 1e-6, erk_dp5 = 1e-6 }

local c = B.cases[1]
local P = hyd.presets.tm101644()
local list = {}
for k = 1, naxes do list[k] = { name = "axis" .. k } end
local one, many = hyd.system(P), hyd.system(hyd.merge(P, { axes = list }))
local command = {}
for k = 1, naxes do command["axis" .. k] = c.command end

print(string.format("case 1, %d axes vs one (%s)", naxes, io.popen("uptime"):read("l") or ""))
print(string.format("%-6s %-8s %-7s %9s %9s %9s %6s %7s %5s %6s %8s %9s", "method", "setting", "axes",
  "median ms", "min ms", "max ms", "steps", "rhs", "jac", "events", "ratio", "max|dx|"))
for _, method in ipairs(methods) do
  local solver = B.solver(method, setting[method])
  local base = { command = c.command, t_end = c.t_end, output_dt = 1e-3, solver = solver }
  local r1, m1, lo1, hi1 = B.time(one, base, reps, batches)
  local rn, mn, lon, hin = B.time(many, { command = command, t_end = c.t_end, output_dt = 1e-3,
    solver = solver }, reps, batches)
  local X1, XN, dx = r1:get("x"), rn:get("axis1.x"), 0
  for i = 1, math.min(#X1, #XN) do dx = math.max(dx, math.abs(X1[i] - XN[i])) end
  for _, row in ipairs { { r1, 1, m1, lo1, hi1, 1 }, { rn, naxes, mn, lon, hin, mn / m1 } } do
    local st = row[1].stats
    print(string.format("%-6s %-8g %-7d %9.3f %9.3f %9.3f %6d %7d %5d %6d %8.2f %9.2e", method,
      setting[method], row[2], row[3], row[4], row[5], st.steps, st.rhs_evals, st.jac_evals,
      st.events, row[6], row[2] == 1 and 0 or dx))
  end
end
