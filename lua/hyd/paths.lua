-- hyd.paths: the names a study varies. "section.key" is a parameter of
-- hyd.params.schema; "controller.key" is an option of hyd.controller.pid (the C
-- list core.pid_keys), so hyd.sweep, hyd.montecarlo, hyd.optimize and hyd.fit can
-- vary controller gains beside the hardware. A study that names controller paths
-- needs a hyd.controller.pid as its controller; each row gets its own PID, built by
-- the C constructor from the study's PID with the row's values put in.
local core = require("hyd.core")
local params = require("hyd.params")

local M = {}

local PID_KEY = {}
for _, k in ipairs(core.pid_keys) do PID_KEY[k] = true end
M.pid_keys = core.pid_keys

local function show(v)
  if type(v) == "string" then return string.format("%q", v) end
  return tostring(v)
end

local axis_kind

--- "controller" for a controller path, "param" for a parameter path, or nil and
--- the message for an unknown one ("<what>: unknown parameter ...; did you mean ...").
function M.kind(path, what)
  if type(path) ~= "string" then
    return nil, string.format("%s: parameter path must be a string, got %s", what, type(path))
  end
  local s, k = path:match("^([^.]+)%.(.+)$")
  if s == "controller" then
    if PID_KEY[k] then return "controller" end
    return nil, string.format("%s: unknown controller path %s (expected controller.<key> with <key> an "
      .. "option of hyd.controller.pid: %s%s)", what, show(path), table.concat(core.pid_keys, ", "),
      params.suggest(k or "", core.pid_keys))
  end
  if s == "axes" then return axis_kind(path, what) end
  if s and params.field(s, k) then return "param" end
  return nil, string.format("%s: unknown parameter %s (expected section.key from hyd.params.schema%s)",
    what, show(path), params.suggest_path(path))
end

--- "param" for a per-axis parameter path "axes.<axis>.<section>.<key>" (a set with
--- axes, lua/hyd/axes.lua; whether the axis exists is the set's to say: M.set_param),
--- or nil and the message.
function axis_kind(path, what)
  local axes = require("hyd.axes")
  local name, s, k = path:match("^axes%.([^.]+)%.([^.]+)%.(.+)$")
  if name and axes.per_axis[s] and params.field(s, k) then return "param" end
  if name and params.field(s, k) then
    return nil, string.format("%s: %s: %s is shared by every axis (one supply): its path is %s.%s", what,
      show(path), s, s, k)
  end
  local near = name and s and params.suggest_path(s .. "." .. k) or ""
  return nil, string.format("%s: unknown parameter %s (expected axes.<axis>.<section>.<key> with a "
    .. "per-axis section: %s%s)", what, show(path), table.concat(axes.axis_sections, ", "),
    (near:gsub("did you mean ", "did you mean axes." .. tostring(name) .. ".")))
end

--- The unit of a controller path's values: the gains per unit of the set's
--- length (in, or m for an SI set).
function M.controller_unit(path, si)
  local k = path:match("^controller%.(.+)$")
  return (core.pid_units[k]:gsub("L", si and "m" or "in"))
end

--- Checks that a study naming controller paths (kinds[path] == "controller") has
--- a hyd.controller.pid; nil or the message.
function M.check_controller(names, controller, what)
  for _, name in ipairs(names) do
    if M.kind(name, what) == "controller" and not (type(controller) == "userdata" and controller.kind == "pid") then
      return string.format("%s: %s needs controller = hyd.controller.pid{...} (got %s)", what, show(name),
        controller == nil and "no controller" or type(controller) == "table" and "a Lua controller"
          or type(controller))
    end
  end
end

--- Sets p[section][key] = v; valve.tau and valve.bandwidth_hz replace each other
--- (a set gives exactly one of them), as hyd.merge does.
--- A per-axis path "axes.aileron.actuator.bore" sets the field of that axis; an
--- axis the set does not have raises, naming the set's axes.
function M.set_param(p, path, v)
  local holder, s, k = require("hyd.axes").locate(p, path)
  if not holder then error(s, 0) end
  params.set(holder, s, k, v)     -- a dotted key in its sub-table (piping.supply.length)
  local row = params.field(s, k)
  if row and row.alt then holder[s][row.alt] = nil end
end

--- The section and key of a parameter path's field: "valve.tau" -> valve, tau;
--- "axes.aileron.actuator.bore" -> actuator, bore.
function M.field_of(path)
  local s, k = path:match("^axes%.[^.]+%.([^.]+)%.(.+)$")
  if s then return s, k end
  return path:match("^([^.]+)%.(.+)$")
end

--- The value of the field at path in p (nil when absent; a per-axis path reads
--- that axis's field).
function M.get_param(p, path)
  local holder, s, k = require("hyd.axes").locate(p, path)
  if not holder then return nil end
  return params.get(holder, s, k)
end

--- The PID controller with the values of the controller paths among names put in:
--- base itself when there are none, else a new one from the C constructor (which
--- raises on a bad value, naming it).
function M.controller(base, names, values)
  local opts
  for j, name in ipairs(names) do
    local k = name:match("^controller%.(.+)$")
    if k then
      if not opts then
        opts = {}
        for _, key in ipairs(core.pid_keys) do opts[key] = base[key] end
      end
      opts[k] = values[j]
    end
  end
  if not opts then return base end
  local ok, c = pcall(core.pid, opts)
  if not ok then error((tostring(c):gsub("^[^\n]-%.lua:%d+: ", "")), 0) end
  return c
end

--- A copy of the parameter set with the values of the parameter paths among names.
function M.params(base, names, values)
  local p = params.copy(base)
  for j, name in ipairs(names) do
    if not name:match("^controller%.") then M.set_param(p, name, values[j]) end
  end
  return p
end

return M
