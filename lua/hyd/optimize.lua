-- hyd.optimize: derivative-free minimisation over NLopt (src/sim/optim.c):
-- Nelder-Mead, BOBYQA, or COBYLA with inequality constraints.
--
--   hyd.optimize{ f = function(x) return value end, x0 = { ... }, lo = { ... }, hi = { ... },
--                 method = "neldermead" | "bobyqa" | "cobyla",
--                 constraints = { function(x) return g end, ... },   -- cobyla: feasible where g <= 0
--                 max_evals = 1000, xtol = 1e-6 (relative), ftol (relative), ftol_abs,
--                 step = { ... } (initial steps), constraint_tol = 0 }
--
-- The study form names what x is: paths = { "controller.kp", "valve.bandwidth_hz", ... }
-- (parameter paths of hyd.params.schema and controller paths of hyd.paths); each
-- evaluation builds the system from params with x put in (and the PID from
-- controller), runs it once (command or reference + controller, t_end, output_dt,
-- solver, load_force or load_torque: sys:simulate's), and calls f(run, x) and each constraint
-- g(run, x) with that run. The result then also has params, controller and run at
-- the best x. The run at x0 goes before NLopt starts, so that the scenario's own
-- errors are hyd.optimize's ("at x0: ..."), not f's.
--
-- Result: x (the best point), f, evals, status ("ok": a tolerance was met;
-- "max_evals"; "failed": NLopt's failure, message says which), message. An error
-- in f or a constraint stops NLopt (nlopt_force_stop, never a longjmp through it)
-- and is raised once NLopt has returned: "hyd.optimize: f failed (evaluation N): ...".
local core = require("hyd.core")
local options = require("hyd.options")
local paths = require("hyd.paths")

local M = {}

-- core.optimize's errors carry the position of the Lua line that called it: the
-- user's own position replaces it (as for any hyd.* function).
local function run_core(o, level)
  local ok, res = pcall(core.optimize, o)
  if ok then return res end
  if type(res) == "string" then error((res:gsub("^[^\n]-optimize%.lua:%d+: ", "", 1)), level + 1) end
  error(res, 0)
end

local BASE_KEYS = { "f", "x0", "lo", "hi", "method", "constraints", "max_evals", "xtol", "ftol",
  "ftol_abs", "step", "constraint_tol" }
local STUDY_KEYS = { "paths", "params", "command", "reference", "controller", "load_force", "load_torque", "t_end",
  "output_dt", "solver" }
local KEYS = {}
for _, k in ipairs(BASE_KEYS) do KEYS[k] = true end
for _, k in ipairs(STUDY_KEYS) do KEYS[k] = true end

local function study(o)
  local what = "hyd.optimize"
  local names = o.paths
  if type(names) ~= "table" or #names == 0 then
    error(what .. ": paths must be a non-empty array of parameter or controller paths", 3)
  end
  for _, name in ipairs(names) do
    local kind, msg = paths.kind(name, what .. ": paths")
    if not kind then error(msg, 3) end
  end
  local hyd = require("hyd")
  local base = o.params or hyd.presets.tm101644()
  local msg = paths.check_controller(names, o.controller, what, base)
  if msg then error(msg, 3) end
  for _, name in ipairs(names) do
    msg = paths.kind(name, what) == "param" and paths.check_param(base, name, what .. ": paths")
    if msg then error(msg, 3) end
  end
  if type(o.x0) == "table" and #o.x0 ~= #names then
    error(string.format("%s: x0 has %d entries, paths %d", what, #o.x0, #names), 3)
  end
  local sim = { command = o.command, reference = o.reference, load_force = o.load_force, load_torque = o.load_torque,
    t_end = o.t_end, output_dt = o.output_dt, solver = o.solver }
  -- One run per point: COBYLA asks for f and every constraint at the same x.
  local last_x, last = nil, nil
  local function at(x)
    if last_x then
      local same = true
      for j = 1, #x do if x[j] ~= last_x[j] then same = false; break end end
      if same then return last end
    end
    local p = paths.params(base, names, x)
    local ctl = o.controller and paths.controller(o.controller, names, x)
    sim.controller = ctl
    local run = hyd.system(p):simulate(sim)
    last_x, last = { table.unpack(x) }, { run = run, params = p, controller = ctl }
    return last
  end
  local function wrap(fn)
    return function(x) return fn(at(x).run, x) end
  end
  -- The scenario's own misuse (a bad command, load or solver option, a set the
  -- rules refuse at x0) is hyd.optimize's, raised here at the caller, not "f failed
  -- (evaluation 1)" from inside NLopt: the run at x0, kept for NLopt's first call.
  if type(o.x0) == "table" then
    local ok, err = pcall(at, o.x0)
    if not ok then error(what .. ": at x0: " .. (tostring(err):gsub("^[^\n]-%.lua:%d+: ", "", 1)), 3) end
  end
  local copts = {}
  for _, k in ipairs(BASE_KEYS) do copts[k] = o[k] end
  if type(o.f) == "function" then copts.f = wrap(o.f) end
  if type(o.constraints) == "table" then
    copts.constraints = {}
    for k, g in ipairs(o.constraints) do
      copts.constraints[k] = type(g) == "function" and wrap(g) or g
    end
  end
  local res = run_core(copts, 4)
  local best = at(res.x)
  res.params, res.controller, res.run = best.params, best.controller, best.run
  res.paths = { table.unpack(names) }
  return res
end

--- hyd.optimize{ f, x0, lo, hi, method, constraints, max_evals, xtol, ftol, ... } or
--- the study form with paths (above) -> { x, f, evals, status, message [, params,
--- controller, run] }.
function M.optimize(o)
  if type(o) ~= "table" then error("hyd.optimize: expected a table of options, got " .. type(o), 2) end
  options.check(o, KEYS, "hyd.optimize")
  if o.paths == nil then
    for _, k in ipairs(STUDY_KEYS) do
      if o[k] ~= nil then
        error("hyd.optimize: " .. k .. " belongs to the study form: give paths = { ... } too", 2)
      end
    end
    local res = run_core(o, 3)
    return res
  end
  local res = study(o)
  return res
end

return M
