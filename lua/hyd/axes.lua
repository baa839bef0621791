-- hyd.axes: parameter sets with several axes on one hydraulic supply.
--
--   { supply = {...}, accumulator = {...}, fluid = {...}, ...,     -- shared
--     axes = { aileron = { valve = {...}, piping = {...}, actuator = {...}, load = {...} },
--              elevator = { ... } } }
--   or a list, in the order given: axes = { { name = "aileron", valve = ..., ... }, ... }
--
-- The shared sections (one supply for every axis) sit at the top level; the per-axis
-- ones (valve, piping, actuator, load, and motor for a rotary axis) in each axis. The
-- core builds one complete single-axis set per axis (the shared sections copied into
-- each, so each is checked by today's rules) plus the names: M.expand. A set without
-- `axes` is today's single-axis set and means one axis whose columns keep their plain
-- names. Problems are messages naming the field by its path, "axes.aileron.valve.
-- deadband = 1.5: expected ...", with a "did you mean" where a name is near.
--
--   axes.is_multi(p)            -> true when p has `axes`
--   axes.expand(p)              -> names, sets (raises the message: level 0)
--   axes.check(p)               -> names, sets, or nil, message (values checked too)
--   axes.locate(p, path)        -> holder, section, key: where path's field lives in p
--                                  ("axes.aileron.actuator.bore" -> the axis's table)
--   axes.per_axis[section]      -> true for a per-axis section
local params = require("hyd.params")
local core = require("hyd.core")

local M = {}

-- Which sections each axis has of its own: those the model does not share (the one
-- supply every axis shares: the schema's row.shared, src/model/axes.c).
local PER_AXIS = {}
for _, row in ipairs(params.schema) do
  if not row.shared then PER_AXIS[row.section] = true end
end
M.per_axis = PER_AXIS
-- In schema order; motor is only needed by a rotary axis (a cylinder's motor is
-- all zeros, as the presets give it).
M.axis_sections, M.shared_sections = {}, {}
for _, s in ipairs(params.sections) do
  table.insert(PER_AXIS[s] and M.axis_sections or M.shared_sections, s)
end
local SHARED = {}
for _, s in ipairs(M.shared_sections) do SHARED[s] = true end
local REQUIRED = {}
for _, s in ipairs(M.axis_sections) do if s ~= "motor" then REQUIRED[#REQUIRED + 1] = s end end

-- The longest axis name, and the most axes (the core's limits: names go into
-- column names such as "aileron.pcap").
M.name_max = core.axis_name_max
M.max_axes = core.max_axes

local function show(v)
  if type(v) == "string" then return string.format("%q", v) end
  return tostring(v)
end

local function fail(msg) error({ axes_msg = msg }, 0) end

function M.is_multi(p)
  return type(p) == "table" and p.axes ~= nil
end

local function check_name(name, where)
  if type(name) ~= "string" then
    fail(string.format("%s = %s: expected an axis name (a string)", where, show(name)))
  end
  if not name:match("^[%a_][%w_]*$") or #name > M.name_max then
    fail(string.format("%s = %s: expected an axis name of letters, digits and _ (not starting "
      .. "with a digit, at most %d characters: it prefixes the axis's columns, %s.x)", where,
      show(name), M.name_max, name:match("^[%w_]+$") and name or "name"))
  end
end

-- The axes of p as a list of { name =, t = the axis's table, where = its path }, in
-- the list's order, or sorted by name for the table by name.
local function axis_list(p)
  local ax = p.axes
  if type(ax) ~= "table" then fail("axes = " .. show(ax) .. ": expected a table of axes by name, "
    .. "or a list of axes with a name each") end
  local n, list, ints, strs = #ax, {}, 0, 0
  for k in pairs(ax) do
    if math.type(k) == "integer" and k >= 1 and k <= n then ints = ints + 1
    elseif type(k) == "string" then strs = strs + 1
    else fail(string.format("axes[%s]: expected axis names as keys, or a list 1..n", show(k))) end
  end
  if ints > 0 and strs > 0 then
    fail("axes: give either a table of axes by name or a list of axes (each with a name), not both")
  end
  if ints + strs == 0 then fail("axes = {}: expected at least one axis") end
  if ints + strs > M.max_axes then
    fail(string.format("axes: %d axes: expected at most %d", ints + strs, M.max_axes))
  end
  if ints > 0 then
    local seen = {}
    for i = 1, n do
      local t, where = ax[i], string.format("axes[%d]", i)
      if type(t) ~= "table" then fail(where .. " = " .. show(t) .. ": expected a table (an axis)") end
      check_name(t.name, where .. ".name")
      if seen[t.name] then
        fail(string.format("%s.name = %q: two axes with the same name (axes[%d] has it too)", where,
          t.name, seen[t.name]))
      end
      seen[t.name] = i
      list[i] = { name = t.name, t = t, where = "axes." .. t.name, list = true }
    end
  else
    for name, t in pairs(ax) do
      check_name(name, "axes key")
      if type(t) ~= "table" then
        fail("axes." .. name .. " = " .. show(t) .. ": expected a table (an axis)")
      end
      if t.name ~= nil and t.name ~= name then
        fail(string.format("axes.%s.name = %s: an axis given by name takes its key as its name "
          .. "(leave name out)", name, show(t.name)))
      end
      list[#list + 1] = { name = name, t = t, where = "axes." .. name }
    end
    table.sort(list, function(a, b) return a.name < b.name end)
  end
  return list
end

-- Checks an axis's own keys: per-axis sections only (and name in the list form).
local function check_axis_keys(a)
  for k, v in pairs(a.t) do
    if k == "name" then
      if not a.list then fail(a.where .. ".name: an axis given by name takes its key as its name") end
    elseif type(k) ~= "string" then
      fail(string.format("%s[%s]: expected a section name (%s)", a.where, show(k),
        table.concat(M.axis_sections, ", ")))
    elseif SHARED[k] then
      fail(string.format("%s.%s: %s is shared by every axis (one supply): give it at the "
        .. "top level, not in an axis", a.where, k, k))
    elseif not PER_AXIS[k] then
      fail(string.format("unknown section %s.%s (an axis has %s)%s", a.where, k,
        table.concat(M.axis_sections, ", "), params.suggest(k, M.axis_sections)))
    elseif type(v) ~= "table" then
      fail(string.format("%s.%s = %s: expected a table of parameters", a.where, k, show(v)))
    end
  end
  for _, s in ipairs(REQUIRED) do
    if a.t[s] == nil then
      fail(string.format("%s: missing section %s (each axis gives %s)", a.where, s,
        table.concat(REQUIRED, ", ")))
    end
  end
  local act = a.t.actuator
  if a.t.motor == nil and type(act) == "table" and act.kind == "rotary" then
    fail(a.where .. ": missing section motor (actuator.kind = \"rotary\" needs the motor's fields)")
  end
end

-- A cylinder's motor section: every field of the schema's motor at 0 (as the presets).
local function no_motor()
  local m = {}
  for _, row in ipairs(params.schema) do
    if row.section == "motor" then params.set(m, "motor", row.key, 0.0) end
  end
  return m.motor
end

-- The names and one complete single-axis set per axis (shared sections copied).
-- Raises { axes_msg = message } for what only the layout can get wrong; the values
-- are hyd.params.validate's to judge (M.check).
local function expand(p)
  if type(p) ~= "table" then fail("parameters must be a table, got " .. type(p)) end
  for k in pairs(p) do
    if PER_AXIS[k] then
      fail(string.format("%s: a per-axis section beside axes: give it in each axis "
        .. "(axes.<name>.%s)", k, k))
    end
  end
  local list = axis_list(p)
  local names, sets = {}, {}
  for i, a in ipairs(list) do
    check_axis_keys(a)
    local set = {}
    for k, v in pairs(p) do
      if k ~= "axes" then set[k] = params.copy(v) end
    end
    for _, s in ipairs(M.axis_sections) do set[s] = params.copy(a.t[s]) end
    if set.motor == nil then set.motor = no_motor() end
    names[i], sets[i] = a.name, set
  end
  return names, sets
end

function M.expand(p)
  local ok, names, sets = pcall(expand, p)
  if ok then return names, sets end
  if type(names) == "table" and names.axes_msg then error(names.axes_msg, 0) end
  error(names, 0)
end

-- A single-axis set's message about axis `name`: each per-axis field path it names
-- ("valve.deadband", "actuator.rod") becomes the axis's ("axes.aileron.valve.deadband").
function M.rename(msg, name)
  return (msg:gsub("()([%a_][%w_]*)(%.[%a_])", function(at, s, rest)
    local before = at > 1 and msg:sub(at - 1, at - 1) or ""
    if PER_AXIS[s] and not before:match("[%w_%.]") then return "axes." .. name .. "." .. s .. rest end
  end))
end

-- names, sets (every one checked), or nil, message [, i, raw]: the message with
-- axis i's paths ("axes.aileron.valve.deadband"), and the single-axis set's own raw
-- message (for hyd.units.si_message, which reads the value it names from set i).
function M.check(p)
  local ok, names, sets = pcall(expand, p)
  if not ok then
    if type(names) == "table" and names.axes_msg then return nil, names.axes_msg end
    error(names, 0)
  end
  for i, set in ipairs(sets) do
    if set.units == "in-lbf" then set.units = nil end
    local vok, msg = params.validate(set)
    if not vok then return nil, M.rename(msg, names[i]), i, msg end
  end
  return names, sets
end

-- Where the field at path lives in p: the table holding its section (p itself, or
-- the axis's table for "axes.<name>.<section>.<key>"), the section and the key; or
-- nil and why ("unknown axis ...; did you mean ...").
function M.locate(p, path)
  local name, rest = path:match("^axes%.([^.]+)%.(.+)$")
  if not name then
    local s, k = path:match("^([^.]+)%.(.+)$")
    return p, s, k
  end
  local s, k = rest:match("^([^.]+)%.(.+)$")
  if not s then return nil, string.format("%s: expected axes.<axis>.<section>.<key>", path) end
  if not PER_AXIS[s] then
    return nil, string.format("%s: %s is not a per-axis section (an axis has %s; %s is shared: "
      .. "%s.%s)", path, s, table.concat(M.axis_sections, ", "), s, s, k)
  end
  if type(p) ~= "table" or type(p.axes) ~= "table" then
    return nil, string.format("%s: the parameter set has no axes", path)
  end
  local lok, list = pcall(axis_list, p)
  if not lok then return nil, type(list) == "table" and list.axes_msg or tostring(list) end
  local known = {}
  for _, a in ipairs(list) do
    if a.name == name then return a.t, s, k end
    known[#known + 1] = a.name
  end
  return nil, string.format("%s: unknown axis %q (the set's axes: %s)%s", path, name,
    table.concat(known, ", "), params.suggest(name, known))
end

-- The table of axis `name` in p (either form), or nil.
function M.find(p, name)
  local ax = type(p) == "table" and p.axes
  if type(ax) ~= "table" then return nil end
  if type(ax[name]) == "table" and type(name) == "string" then return ax[name] end
  for _, a in ipairs(ax) do
    if type(a) == "table" and a.name == name then return a end
  end
  return nil
end

-- The axis names of p (nil for a single-axis set), in the columns' order.
function M.names(p)
  if not M.is_multi(p) then return nil end
  local ok, list = pcall(axis_list, p)
  if not ok then return nil end
  local out = {}
  for i, a in ipairs(list) do out[i] = a.name end
  return out
end

return M
