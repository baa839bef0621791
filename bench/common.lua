-- bench/common.lua: shared by the Lua benchmarks: the paper's three commands,
-- timing (median/min/max of in-process runs) and max |dx| against a reference.
local hyd = require("hyd")
local M = {}

M.cases = hyd.presets.tm101644_cases()

function M.median(t)
  local s = { table.unpack(t) }
  table.sort(s)
  local n = #s
  return n % 2 == 1 and s[(n + 1) // 2] or (s[n // 2] + s[n // 2 + 1]) / 2, s[1], s[n]
end

-- Runs sys:simulate(opts) reps x batches times; returns the last run and the
-- median, min and max time in ms.
function M.time(sys, opts, reps, batches)
  local times, run = {}, nil
  for _ = 1, batches do
    for _ = 1, reps do
      local t0 = os.clock()
      run = sys:simulate(opts)
      times[#times + 1] = (os.clock() - t0) * 1e3
    end
  end
  local med, lo, hi = M.median(times)
  return run, med, lo, hi
end

-- The tight-tolerance reference of a case, sampled every 1 ms.
function M.reference(sys, c)
  return sys:simulate{ command = c.command, t_end = c.t_end, output_dt = 1e-3,
                       solver = { rtol = 1e-11 } }
end

function M.maxdx(run, ref)
  local X, R = run:get("x"), ref:get("x")
  assert(#X == #R, "sample counts differ")
  local m = 0
  for i = 1, #X do m = math.max(m, math.abs(X[i] - R[i])) end
  return m
end

-- solver table of a method at a setting (rtol for CVODE and erk, dt for rk4);
-- "erk_bs3" / "erk_dp5" name erk with its pair.
function M.solver(method, v)
  if method == "rk4" then return { method = "rk4", dt = v } end
  local pair = method:match("^erk_(%w+)$")
  if pair then return { method = "erk", pair = pair, rtol = v } end
  return { method = method, rtol = v }
end

return M
