-- hyd.tools: helpers for parameter sets, on top of hyd.params' schema.
--
--   tools.merge(params, overrides) -> a new parameter table
--     A deep copy of params with overrides merged in, section by section:
--       hyd.merge(p, { valve = { bandwidth_hz = 50 }, accumulator = { volume = 10 } })
--     A key may also be a dotted path: { ["valve.bandwidth_hz"] = 50 }.
--     Keys the parameter schema does not have are refused, with a suggestion:
--       hyd.merge: unknown parameter valve.bandwith_hz; did you mean valve.bandwidth_hz?
--     valve.tau and valve.bandwidth_hz are alternatives: overriding one drops the
--     other from the copy. Values are not range-checked here (hyd.system does
--     that); replacing a section by a non-table is refused. Neither argument is
--     modified.
--
--   tools.describe(params [, file]) -> text
--     Every parameter of the schema, one line each in schema order: its path,
--     value ("(unset)" if absent), unit (the SI unit for a set with units = "si"),
--     listing name and meaning, like the comment block of the paper's listing.
--     Returned; written only when file (an open file) is given, so
--     print(hyd.describe(p)) shows it once. (false, as before, writes nothing.)
local params = require("hyd.params")

local M = {}

local function show(v)
  if type(v) == "string" then return string.format("%q", v) end
  if type(v) == "table" then   -- valve.lap, valve.flow_curve: { pa = 0.02, ... }, { { 0, 0 }, ... }
    local parts, keys = {}, {}
    for i = 1, #v do parts[#parts + 1] = show(v[i]) end
    for k in pairs(v) do if type(k) ~= "number" then keys[#keys + 1] = tostring(k) end end
    table.sort(keys)
    for _, k in ipairs(keys) do parts[#parts + 1] = k .. " = " .. show(v[k]) end
    return "{ " .. table.concat(parts, ", ") .. " }"
  end
  if type(v) == "number" then
    if v ~= v then return "nan" end
    if math.type(v) == "float" and v == math.floor(v) and math.abs(v) < 1e15 then
      return string.format("%.1f", v)
    end
    return string.format("%.10g", v)
  end
  return tostring(v)
end

local SECTIONS = {}
for _, s in ipairs(params.sections) do SECTIONS[s] = true end


-- Applies one override (section, key, value) to the copy c.
local function put(c, section, key, value)
  local sec = c[section]
  if type(sec) ~= "table" then
    -- an unknown section: validation below names it
    sec = {}
    c[section] = sec
  end
  -- a sub-table (piping.supply = { ... }): merged field by field, and a dotted
  -- key ("supply.length") lands in it
  local subs = params.subtables[section]
  if subs and type(key) == "string" then
    local sub, leaf = key:match("^([^.]+)%.(.+)$")
    if sub and subs[sub] then
      if type(sec[sub]) ~= "table" then sec[sub] = {} end
      sec[sub][leaf] = params.copy(value)
      return
    end
    if subs[key] and type(value) == "table" then
      for k, v in pairs(value) do put(c, section, key .. "." .. tostring(k), v) end
      return
    end
  end
  -- alternatives (valve.tau, valve.bandwidth_hz): giving one drops the other
  local row = params.field(section, key)
  if row and row.alt and value ~= nil then sec[row.alt] = nil end
  sec[key] = params.copy(value)
end

-- overrides.axes (lua/hyd/axes.lua) merged axis by axis into c: an axis c has (by
-- name, in either form) takes the axis's overrides section by section; a new one
-- starts from the per-axis sections of c's top level (a single-axis set used as
-- the template: hyd.merge(hyd.presets.tm101644(), { axes = { aileron = {...} } })),
-- which then leave the top level.
local function merge_axes(c, ov)
  local axes = require("hyd.axes")
  if type(ov) ~= "table" then
    c.axes = ov   -- validation names it
    return
  end
  local template
  if c.axes == nil then
    template = {}
    for s in pairs(axes.per_axis) do template[s], c[s] = c[s], nil end
    c.axes = {}
  end
  local list = #ov > 0
  for k, a in pairs(ov) do
    local name = list and type(a) == "table" and a.name or k
    local target = axes.find(c, name)
    if type(a) ~= "table" then
      c.axes[k] = a   -- validation names it
    else
      if not target then
        target = params.copy(template or {})
        if list then c.axes[#c.axes + 1] = target else c.axes[k] = target end
      end
      for sk, sv in pairs(a) do
        if type(sv) ~= "table" then target[sk] = sv   -- an axis's name (or a bad value)
        else for kk, vv in pairs(sv) do put(target, sk, kk, vv) end end
      end
    end
  end
end

function M.merge(p, overrides)
  if type(p) ~= "table" then
    error("hyd.merge: params must be a table, got " .. type(p), 2)
  end
  if overrides ~= nil and type(overrides) ~= "table" then
    error("hyd.merge: overrides must be a table, got " .. type(overrides), 2)
  end
  local c = params.copy(p)
  for k, v in pairs(overrides or {}) do
    local section, key = nil, nil
    if type(k) == "string" then section, key = k:match("^([^.]+)%.(.+)$") end
    if k == "axes" then
      merge_axes(c, v)
    elseif section == "axes" then
      local holder, s, kk = require("hyd.axes").locate(c, k)
      if not holder then error("hyd.merge: " .. s, 2) end
      put(holder, s, kk, v)
    elseif section then
      put(c, section, key, v)
    elseif type(v) == "table" then
      if c[k] ~= nil and type(c[k]) ~= "table" then
        error(string.format("hyd.merge: %s = %s: a table cannot replace the value %s",
          tostring(k), tostring(v), show(c[k])), 2)
      end
      for kk, vv in pairs(v) do put(c, k, kk, vv) end
    elseif type(c[k]) == "table" or SECTIONS[k] then
      error(string.format("hyd.merge: %s = %s: expected a table of overrides for the section",
        tostring(k), show(v)), 2)
    else
      c[k] = v   -- a top-level field such as name or variant
    end
  end
  -- The schema decides which keys exist; validate reports unknown keys before
  -- any value problem, with its "did you mean".
  local ok, msg = params.validate(c)
  if not ok and (msg:match("^unknown parameter") or msg:match("^unknown section")
      or msg:match(": expected a table of parameters$")
      or msg:match(": expected a string$")) then
    error("hyd.merge: " .. msg, 2)
  end
  return c
end

function M.describe(p, file)
  if type(p) ~= "table" then
    error("hyd.describe: params must be a table, got " .. type(p), 2)
  end
  if file ~= nil and file ~= false and io.type(file) ~= "file" then
    error("hyd.describe: file must be an open file or false, got " .. type(file), 2)
  end
  local rows, w = {}, { #"parameter", #"value", #"unit", #"listing" }
  -- a set with axes: the shared fields, then each axis's as axes.<name>.<path>
  local axes = require("hyd.axes")
  local names = axes.names(p)
  local function add(holder, prefix, per_axis)
    for _, row in ipairs(params.schema) do
      if per_axis == nil or (axes.per_axis[row.section] or false) == per_axis then
        local v = params.get(holder, row.section, row.key)
        local unit = p.units == "si" and row.si_unit or row.unit
        local cells = { prefix .. row.path, v == nil and "(unset)" or show(v), unit, row.listing, row.meaning }
        for i = 1, 4 do w[i] = math.max(w[i], #cells[i]) end
        rows[#rows + 1] = cells
      end
    end
  end
  if names then
    add(p, "", false)
    for _, name in ipairs(names) do add(axes.find(p, name), "axes." .. name .. ".", true) end
  else
    add(p, "")
  end
  local out = {}
  local title = "hyd parameters"
  if p.name then title = title .. " " .. tostring(p.name) end
  if p.variant then title = title .. " (variant " .. tostring(p.variant) .. ")" end
  out[#out + 1] = title
  local fmt = string.format("  %%-%ds %%-%ds %%-%ds %%-%ds %%s", w[1], w[2], w[3], w[4])
  out[#out + 1] = string.format(fmt, "parameter", "value", "unit", "listing", "meaning")
  for _, cells in ipairs(rows) do
    out[#out + 1] = (string.format(fmt, table.unpack(cells)):gsub("%s+$", ""))
  end
  local text = table.concat(out, "\n") .. "\n"
  if file then file:write(text) end
  return text
end

return M
