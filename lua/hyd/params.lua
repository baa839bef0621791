-- hyd.params: a parameter set's schema and its validation, on top of the C table
-- (src/model/schema.c, exported as hyd.core.schema()): every field of TM-101644's
-- listing with its unit, SI unit, listing name, meaning and rule, and the
-- cross-field rules. The C core reads and checks a set through that table; this
-- module adds what only Lua does: refusing unknown keys with a "did you mean".
-- hyd.system() validates with this before the C core builds the system.
local core = require("hyd.core")

local M = {}

-- Row i's section and key, all that checking a set's names needs; the full rows
-- (core.schema(): units, listing names, meanings, rules) are built on first use
-- of M.schema, M.field, M.subtables, M.cross_rules or M.derived (the lazy table
-- at the end), not by every script that only builds a system.
local SECS, FKEYS = core.schema_keys()

-- M.schema: one row per field, as the C table gives it (row.section, row.key, row.unit,
-- row.si_unit, row.si_factor, row.si_per, row.listing, row.meaning, row.rule,
-- row.alt, row.choices, row.optional, row.cfield, row.offset), and positionally
-- { section, key, unit, listing, meaning, rule } as this table always was.
-- Rules: "pos" (> 0), "nonneg" (>= 0), "frac" ([0, 1)), "any" (finite), "gamma"
-- ((1, 2]), "enum" (one of row.choices; absent = the first).
-- M.cross_rules: the cross-field rules the core checks after every field passed
-- its own rule, in words (the C validator, hyd_params_check, is their definition).
-- M.derived: the quantities the INITIAL section derives (sys:derived() gives their values).
local function full_schema()
  local S = core.schema()
  for _, row in ipairs(S.params) do
    row[1], row[2], row[3], row[4], row[5], row[6] = row.section, row.key, row.unit, row.listing,
      row.meaning, row.rule
  end
  return S
end

local META = { name = "string", variant = "string" }

local function show(v)
  if type(v) == "string" then return string.format("%q", v) end
  if v ~= v then return "nan" end
  return tostring(v)
end

-- "; did you mean X?" for the candidate nearest to name, or "" when none is near
-- (hyd.options: the one edit distance, in C, that option keys use too).
local suggest = require("hyd.options").suggest

M.suggest = suggest

-- Problems travel as an error object that validate() turns into nil, message.
local Problem = {}
local function fail(msg) error(setmetatable({ msg = msg }, Problem), 0) end

-- The fields of the schema, by section: sections[section][key] = the row's index.
-- order: the sections in the schema's order (as core.schema().sections).
local sections, order, KEYS = {}, {}, {}
for i, s in ipairs(SECS) do
  if not sections[s] then
    sections[s], KEYS[s] = {}, {}
    order[#order + 1] = s
  end
  sections[s][FKEYS[i]] = i
  table.insert(KEYS[s], FKEYS[i])
end
M.sections = order

-- A dotted key "sub.leaf" is the field leaf of the sub-table section.sub (a
-- segmented line, piping.supply = { length, diameter, segments }), which a set
-- gives whole or leaves out: SUBS[section][sub][leaf] = the row's index
-- (M.subtables: the same with the rows).
local SUBS = {}
for i, s in ipairs(SECS) do
  local sub, leaf = FKEYS[i]:match("^([^.]+)%.(.+)$")
  if sub then
    SUBS[s] = SUBS[s] or {}
    SUBS[s][sub] = SUBS[s][sub] or {}
    SUBS[s][sub][leaf] = i
  end
end

-- The value of field section.key in set p (nil when absent), a dotted key read
-- from its sub-table.
function M.get(p, section, key)
  local t = type(p) == "table" and p[section]
  if type(t) ~= "table" then return nil end
  local sub, leaf = key:match("^([^.]+)%.(.+)$")
  if sub then
    t = t[sub]
    if type(t) ~= "table" then return nil end
    key = leaf
  end
  return t[key]
end

-- Sets field section.key of p to v, making the section (and sub-table) tables
-- it needs.
function M.set(p, section, key, v)
  if type(p[section]) ~= "table" then p[section] = {} end
  local t = p[section]
  local sub, leaf = key:match("^([^.]+)%.(.+)$")
  if sub then
    if type(t[sub]) ~= "table" then t[sub] = {} end
    t, key = t[sub], leaf
  end
  t[key] = v
end

-- "; did you mean X?" for an unknown "section.key": a key of its section within the
-- small edit distance of the key alone (so actuator.force suggests nothing, while
-- actuator.broe suggests actuator.bore), else the same key in another section, else a
-- near whole path (a misspelt section); "" when nothing is close.
function M.suggest_path(path)
  path = tostring(path)
  local s, k = path:match("^([^.]+)%.(.+)$")
  if s and KEYS[s] then
    local near = core.suggest(k, KEYS[s])
    if near then return "; did you mean " .. s .. "." .. near .. "?" end
  end
  if k then
    for _, sec in ipairs(order) do
      if sections[sec][k] then return "; did you mean " .. sec .. "." .. k .. "?" end
    end
  end
  if s and KEYS[s] then return "" end
  local paths = {}
  for i, sec in ipairs(SECS) do paths[i] = sec .. "." .. FKEYS[i] end
  return suggest(path, paths)
end

-- The row of section.key, or nil.
function M.field(section, key)
  local i = sections[section] and sections[section][key]
  return i and M.schema[i]
end

local check

-- Returns p, or nil and a message naming the first bad field, its value and
-- what was expected.
function M.validate(p)
  local ok, err = pcall(check, p)
  if ok then return p end
  if getmetatable(err) == Problem then return nil, err.msg end
  error(err, 0)
end

-- The keys: what only Lua can judge (unknown names, with a suggestion). Then the
-- core reads the set through the schema and checks every field and cross-field
-- rule (hyd.core.check_params), in the order of the C table.
function check(p)
  if type(p) ~= "table" then fail("parameters must be a table, got " .. type(p)) end
  if p.axes ~= nil then
    -- several axes on one supply: each axis's complete set checked (lua/hyd/axes.lua)
    local names, msg = require("hyd.axes").check(p)
    if not names then fail(msg) end
    return p
  end
  for k, v in pairs(p) do
    if META[k] then
      if type(v) ~= META[k] then fail(string.format("%s = %s: expected a %s", k, show(v), META[k])) end
    elseif not sections[k] then
      fail("unknown parameter section " .. show(k) .. suggest(tostring(k), order))
    elseif type(v) ~= "table" then
      fail(string.format("%s = %s: expected a table of parameters", k, show(v)))
    end
  end
  for _, s in ipairs(order) do
    local sec = p[s]
    if sec == nil then
      -- Sets written before a component existed lack its section: say how to fill it.
      fail("missing parameter section " .. s .. " (hyd.merge(hyd.presets.tm101644(), p)"
        .. " fills every section missing from p with the preset's values)")
    end
    for k, v in pairs(sec) do
      local sub = SUBS[s] and SUBS[s][k]
      if sub then
        if type(v) ~= "table" then
          local names = {}
          for leaf in pairs(sub) do names[#names + 1] = leaf end
          table.sort(names)
          fail(string.format("%s.%s = %s: expected a table { %s } (or none)", s, k, show(v),
            table.concat(names, ", ")))
        end
        for leaf in pairs(v) do
          if not sub[leaf] then
            local path = s .. "." .. k .. "." .. tostring(leaf)
            fail("unknown parameter " .. path .. M.suggest_path(path))
          end
        end
      elseif type(k) == "string" and k:find(".", 1, true) and sections[s][k] then
        local sb, leaf = k:match("^([^.]+)%.(.+)$")
        fail(string.format("unknown parameter %s[%q]: a sub-table's field is given as %s.%s = { %s = ... }",
          s, k, s, sb, leaf))
      elseif not sections[s][k] then
        fail("unknown parameter " .. s .. "." .. tostring(k) .. M.suggest_path(s .. "." .. tostring(k)))
      end
    end
  end
  local msg = core.check_params(p)
  if msg then fail(msg) end
  return p
end

-- A deep copy, so a system never shares its table with the caller's edits.
function M.copy(t)
  if type(t) ~= "table" then return t end
  local c = {}
  for k, v in pairs(t) do c[k] = M.copy(v) end
  return c
end

-- hyd.params.save(p, path) and hyd.params.load(path): parameter files
-- (lua/hyd/paramfile.lua), loaded on first use.
function M.save(p, path) return require("hyd.paramfile").save(p, path) end
function M.load(path) return require("hyd.paramfile").load(path) end

-- The full schema's tables, built once when first read.
setmetatable(M, { __index = function(t, k)
  if k == "schema" or k == "cross_rules" or k == "derived" then
    local S = full_schema()
    rawset(t, "schema", S.params)
    rawset(t, "cross_rules", S.cross_rules)
    rawset(t, "derived", S.derived)
    return rawget(t, k)
  elseif k == "subtables" then
    local subs = {}
    for s, bysub in pairs(SUBS) do
      subs[s] = {}
      for sub, leaves in pairs(bysub) do
        subs[s][sub] = {}
        for leaf, i in pairs(leaves) do subs[s][sub][leaf] = t.schema[i] end
      end
    end
    rawset(t, k, subs)
    return subs
  end
end })

return M
