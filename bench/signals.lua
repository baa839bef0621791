-- bench/signals.lua: a command built from C signals against the same command as
-- a Lua function (hyd.signal.fn): time per run and per RHS evaluation. Measures,
-- never asserts.   hydlua bench/signals.lua [reps=20] [batches=5]
package.path = (arg and arg[0] and arg[0]:match("^(.*)/[^/]*$") or "bench") .. "/?.lua;" .. package.path
local hyd = require("hyd")
local B = require("common")
local S = hyd.signal
local reps, batches = tonumber(arg and arg[1]) or 20, tonumber(arg and arg[2]) or 5

local sys = hyd.system(hyd.presets.tm101644())
local c_sig = 0.3 * (S.step(0.2) - S.step(0.7))
local lua_fn = S.fn(function(t) return (t >= 0.2 and t < 0.7) and 0.3 or 0.0 end)
local via_c = S.fn(function(t) return c_sig(t) end)    -- a Lua function calling a C signal

print(string.format("%-22s %-6s %10s %10s %10s %7s %7s %12s", "command", "method", "median ms",
  "min ms", "max ms", "steps", "rhs", "ns per rhs"))
for _, method in ipairs { "bdf", "rk4" } do
  local solver = B.solver(method, method == "rk4" and 1e-3 or 1e-6)
  for _, c in ipairs { { "C signals", c_sig }, { "Lua function", lua_fn },
                       { "Lua fn -> C signal", via_c } } do
    local run, med, lo, hi = B.time(sys, { command = c[2], t_end = 1.0, output_dt = 1.0,
      solver = solver }, reps, batches)
    print(string.format("%-22s %-6s %10.3f %10.3f %10.3f %7d %7d %12.1f", c[1], method, med, lo,
      hi, run.stats.steps, run.stats.rhs_evals, med * 1e6 / run.stats.rhs_evals))
  end
end
