-- hyd.sensitivity: the sensitivity Jacobian for estimation (hyd.fit and anything
-- that fits a model to samples): for a parameter set with the values x put in at
-- the paths, one sys:sensitivity run (CVODES, docs/MODEL.md section 12) sampled at
-- the given times for the given columns, as rows ordered column-major (every time
-- of columns[1], then columns[2], ...):
--
--   local J = hyd.sensitivity.jacobian{ params = p, paths = { "fluid.bulk_modulus" },
--     x = { 1.2e5 }, command = sig, t_end = 1, output_dt = 1e-3, solver = { rtol = 1e-8 },
--     times = { 0.1, 0.2 }, columns = { "x", "pcap" } }
--   J.y[k], J.jac[k][j] = d y[k] / d x[j], J.cols[j][k] (the same, by parameter),
--   J.rows[k] = { column =, t = }, J.run, J.status, J.message
--
-- A set with axes takes its paths as the studies name them ("axes.aileron.valve.
-- rated_flow", "fluid.bulk_modulus"), columns "aileron.x" / "pacc" and its inputs by
-- axis name, as sys:sensitivity does.
-- A closed loop takes reference and controller (a hyd.controller.pid) instead of
-- command, and its gains as paths "controller.kp" (ki, kd) with their values in x.
-- Values are those run:at gives: exact at multiples of output_dt, linear between.
-- A failed or interrupted run comes back with its status and message and without
-- y, jac or cols; misuse raises, naming the field.
local params = require("hyd.params")
local paths = require("hyd.paths")
local options = require("hyd.options")

local M = {}

local KEYS = { "params", "paths", "x", "command", "reference", "controller", "load_force",
  "load_torque", "t_end", "output_dt", "solver", "times", "columns" }

local function bad(fmt, ...) error(string.format("hyd.sensitivity.jacobian: " .. fmt, ...), 3) end

local function list(o, key, kind)
  local v = o[key]
  if type(v) ~= "table" or #v == 0 then bad("%s must be a non-empty list of %ss, got %s", key, kind, type(v)) end
  for i, e in ipairs(v) do
    if type(e) ~= kind then bad("%s[%d] must be a %s, got %s", key, i, kind, type(e)) end
  end
  return v
end

function M.jacobian(o)
  local hyd = require("hyd")
  if type(o) ~= "table" then bad("expected an options table, got %s", type(o)) end
  options.check(o, KEYS, "hyd.sensitivity.jacobian", 1)
  local names = list(o, "paths", "string")
  local times = list(o, "times", "number")
  local columns = list(o, "columns", "string")
  local p = o.params or hyd.presets.tm101644()
  if type(p) ~= "table" then bad("params must be a parameter table, got %s", type(p)) end
  for _, name in ipairs(names) do
    local kind, err = paths.kind(name, "hyd.sensitivity.jacobian")
    if not kind then error(err, 2) end
  end
  local controller = o.controller
  if o.x ~= nil then
    if type(o.x) ~= "table" or #o.x ~= #names then
      bad("x must list one value per path (%d), got %s", #names, type(o.x) == "table" and #o.x or type(o.x))
    end
    for j, v in ipairs(o.x) do
      if type(v) ~= "number" then bad("x[%d] must be a number, got %s", j, type(v)) end
    end
    p = paths.params(p, names, o.x)
    -- a gain's value goes into a copy of the PID (sys:sensitivity refuses a gain
    -- without one, by name)
    if controller ~= nil then controller = paths.controller(controller, names, o.x) end
  else
    p = params.copy(p)
  end
  local t_last = 0
  for i, t in ipairs(times) do
    if t < 0 or t ~= t then bad("times[%d] = %s: expected a time >= 0", i, tostring(t)) end
    if t > t_last then t_last = t end
  end
  local t_end = o.t_end or t_last
  if type(t_end) == "number" and t_last > t_end then
    bad("times reach %s s, past t_end = %s s", tostring(t_last), tostring(t_end))
  end
  local run = hyd.system(p):sensitivity{ command = o.command, reference = o.reference,
    controller = controller, load_force = o.load_force,
    load_torque = o.load_torque, t_end = t_end, output_dt = o.output_dt, solver = o.solver,
    params = names, columns = columns }
  local J = { run = run, status = run.status, message = run.message, rows = {} }
  for _, c in ipairs(columns) do
    for _, t in ipairs(times) do J.rows[#J.rows + 1] = { column = c, t = t } end
  end
  if run.status ~= "ok" then return J end
  local y, jac, cols = {}, {}, {}
  for j = 1, #names do cols[j] = {} end
  for k, row in ipairs(J.rows) do
    y[k] = run:at(row.t, row.column)
    jac[k] = {}
    for j, name in ipairs(names) do
      local d = run:at(row.t, "d(" .. row.column .. ")/d(" .. name .. ")")
      jac[k][j], cols[j][k] = d, d
    end
  end
  J.y, J.jac, J.cols = y, jac, cols
  return J
end

return M
