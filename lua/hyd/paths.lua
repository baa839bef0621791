-- hyd.paths: the names a study varies. "section.key" is a parameter of
-- hyd.params.schema; "controller.key" is an option of hyd.controller.pid (the C
-- list core.pid_keys), so hyd.sweep, hyd.montecarlo, hyd.optimize and hyd.fit can
-- vary controller gains beside the hardware. A study that names controller paths
-- needs a hyd.controller.pid as its controller; each row gets its own PID, built by
-- the C constructor from the study's PID with the row's values put in. A set with
-- axes has a controller per axis (controller = { aileron = pid }): its gains are
-- "axes.aileron.controller.kp".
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

--- The axis (false for "controller.kp") and the key of a controller path
--- ("axes.aileron.controller.kp": "aileron", "kp"), or nil for another path.
function M.controller_of(path)
  local k = type(path) == "string" and path:match("^controller%.(.+)$")
  if k then return false, k end
  local a, ak = path:match("^axes%.([^.]+)%.controller%.(.+)$")
  if a then return a, ak end
  return nil
end

local function unknown_controller(path, what, k)
  return nil, string.format("%s: unknown controller path %s (expected %s<key> with <key> an "
    .. "option of hyd.controller.pid: %s%s)", what, show(path), path:match("^(.-controller%.)"),
    table.concat(core.pid_keys, ", "), params.suggest(k or "", core.pid_keys))
end

--- "controller" for a controller path, "param" for a parameter path, or nil and
--- the message for an unknown one ("<what>: unknown parameter ...; did you mean ...").
function M.kind(path, what)
  if type(path) ~= "string" then
    return nil, string.format("%s: parameter path must be a string, got %s", what, type(path))
  end
  local s, k = path:match("^([^.]+)%.(.+)$")
  local axis, ck = M.controller_of(path)
  if axis ~= nil then
    if PID_KEY[ck] then return "controller" end
    return unknown_controller(path, what, ck)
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
  local _, k = M.controller_of(path)
  return (core.pid_units[k]:gsub("L", si and "m" or "in"))
end

local function what_is(c)
  if c == nil then return "no controller" end
  if type(c) == "table" then return c.update and "a Lua controller" or "a table" end
  return type(c)
end

--- Checks that the controller paths among names have a hyd.controller.pid to vary:
--- the study's controller, or for a set p with axes its controller[axis] (the path
--- "axes.<axis>.controller.<key>"); nil or the message.
function M.check_controller(names, controller, what, p)
  local axes = require("hyd.axes")
  local axis_names = axes.names(p)
  for _, name in ipairs(names) do
    local axis, k = M.controller_of(name)
    if axis == false and axis_names then
      return string.format("%s: %s: a set with axes has a controller per axis: its gains are "
        .. "axes.<axis>.controller.%s (axes: %s)", what, show(name), k, table.concat(axis_names, ", "))
    elseif axis and not axis_names then
      return string.format("%s: %s names an axis, but params has no axes (its gains are controller.%s)",
        what, show(name), k)
    elseif axis then
      local known = false
      for _, a in ipairs(axis_names) do known = known or a == axis end
      if not known then
        return string.format("%s: %s: unknown axis %s (the set's axes: %s)%s", what, show(name), show(axis),
          table.concat(axis_names, ", "), params.suggest(axis, axis_names))
      end
      local by_axis = type(controller) == "table" and controller.update == nil
      local c = by_axis and controller[axis] or nil
      if not (type(c) == "userdata" and c.kind == "pid") then
        return string.format("%s: %s needs controller.%s = hyd.controller.pid{...} (got %s)", what, show(name),
          axis, (by_axis or controller == nil) and what_is(c) or "controller = " .. what_is(controller))
      end
    elseif axis == false and not (type(controller) == "userdata" and controller.kind == "pid") then
      return string.format("%s: %s needs controller = hyd.controller.pid{...} (got %s)", what, show(name),
        what_is(controller))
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

--- nil, or the message when the parameter path names a field set p has not: an
--- axis it has not ("axes.b1.actuator.bore"), or a per-axis field without its axis
--- in a set with axes ("actuator.bore"). A study checks its paths so before any run.
function M.check_param(p, path, what)
  local axes = require("hyd.axes")
  local holder, why = axes.locate(p, path)
  if not holder then return string.format("%s: %s", what, why) end
  local names = axes.names(p)
  local sec = M.field_of(path)
  if names and holder == p and axes.per_axis[sec] then
    return string.format("%s: %s: %s is each axis's: its path is axes.<axis>.%s (axes: %s)", what, show(path),
      sec, path, table.concat(names, ", "))
  end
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

-- A PID built by the C constructor from base's options with those of opts put in
-- (it raises on a bad value, naming it, without a location).
local function pid_with(base, opts)
  local all = {}
  for _, key in ipairs(core.pid_keys) do all[key] = base[key] end
  for key, v in pairs(opts) do all[key] = v end
  local ok, c = pcall(core.pid, all)
  if not ok then error((tostring(c):gsub("^[^\n]-%.lua:%d+: ", "")), 0) end
  return c
end

--- The controller with the values of the controller paths among names put in:
--- base itself when there are none, else a new PID (a set with axes: a copy of
--- the table by axis name, a new PID for each axis whose gains are among names).
function M.controller(base, names, values)
  local per, plain = {}, nil
  for j, name in ipairs(names) do
    local axis, k = M.controller_of(name)
    if axis == false then
      plain = plain or {}
      plain[k] = values[j]
    elseif axis then
      per[axis] = per[axis] or {}
      per[axis][k] = values[j]
    end
  end
  if plain then return pid_with(base, plain) end
  if next(per) == nil then return base end
  local out = {}
  for a, c in pairs(base) do out[a] = c end
  for a, opts in pairs(per) do out[a] = pid_with(base[a], opts) end
  return out
end

--- A copy of the parameter set with the values of the parameter paths among names.
function M.params(base, names, values)
  local p = params.copy(base)
  for j, name in ipairs(names) do
    if M.controller_of(name) == nil then M.set_param(p, name, values[j]) end
  end
  return p
end

return M
