-- hyd.study_options: the readers of a study's options (hyd.sweep, hyd.montecarlo):
-- the option keys, parameter paths, { name = value } lists, output specs, shard,
-- workers and chunk. A misuse raises a MISUSE value (bad) that entry, the public
-- functions' wrapper, re-raises as a plain message at their caller's line, so
-- these readers may sit at any depth below it.
local core = require("hyd.core")
local params = require("hyd.params")
local options = require("hyd.options")
local hyd_paths = require("hyd.paths")

local fmt = string.format

-- --- errors -------------------------------------------------------------------------

local MISUSE = {}
local function bad(...)
  error(setmetatable({ msg = fmt(...) }, MISUSE), 0)
end

-- Runs f(...) and re-raises a misuse as a plain message at the public caller.
local function entry(f, ...)
  local res = table.pack(pcall(f, ...))
  if res[1] then return table.unpack(res, 2, res.n) end
  local err = res[2]
  if getmetatable(err) == MISUSE then error(err.msg, 3) end
  error(err, 0)
end

local function show(v)
  if type(v) == "string" then return fmt("%q", v) end
  return tostring(v)
end

local function check_keys(t, allowed, what)
  local msg = options.message(t, allowed, what)
  if msg then bad("%s", msg) end
end

local function set_of(list)
  local s = {}
  for _, v in ipairs(list) do s[v] = true end
  return s
end

-- --- parameter paths ------------------------------------------------------------------

local UNIT = {}
for _, row in ipairs(params.schema) do
  local path = row[1] .. "." .. row[2]
  UNIT[path] = row[3]
end

-- A parameter path (section.key of the schema) or a controller path
-- (controller.kp: an option of hyd.controller.pid, hyd.paths).
local function check_path(path, what)
  local kind, msg = hyd_paths.kind(path, what)
  if not kind then bad("%s", msg) end
  return path
end

-- { key = value } (sorted by key) or { { key, value }, ... } (in that order) as
-- two arrays.
local function named_list(t, what)
  if type(t) ~= "table" then bad("%s: expected a table, got %s", what, type(t)) end
  local names, values, seen = {}, {}, {}
  if #t > 0 then
    for i, pair in ipairs(t) do
      if type(pair) ~= "table" or type(pair[1]) ~= "string" or pair[2] == nil then
        bad("%s[%d]: expected a { name, value } pair", what, i)
      end
      if seen[pair[1]] then bad("%s: %s appears twice", what, show(pair[1])) end
      seen[pair[1]] = true
      names[i], values[i] = pair[1], pair[2]
    end
    for k in pairs(t) do
      if math.type(k) ~= "integer" then bad("%s: mixes { name, value } pairs and named entries", what) end
    end
  else
    for k in pairs(t) do
      if type(k) ~= "string" then bad("%s: keys must be strings, got %s", what, show(k)) end
      names[#names + 1] = k
    end
    table.sort(names)
    for i, k in ipairs(names) do values[i] = t[k] end
  end
  return names, values
end

-- --- outputs -----------------------------------------------------------------------------

-- Every column a run can have, from the C table (src/model/columns.c): which runs
-- have it (when) and its units.
local COLUMN = {}
for _, c in ipairs(core.column_table) do COLUMN[c.name] = c end
local STAT = set_of(core.stat_names)
local WINDOWED = set_of { "max", "min", "absmax", "ptp", "mean", "rms", "tmax", "tmin" }
local RESERVED = set_of { "i", "status", "message" }

local function split(s)
  local parts = {}
  for piece in (s .. ":"):gmatch("([^:]*):") do parts[#parts + 1] = piece end
  return parts
end

local OUTPUT_RULE = "\"op:column\" (op: max min absmax ptp mean rms tmax tmin final), "
  .. "\"op:column:t0:t1\" (a time window), \"at:T:column\" or \"stat:name\""

-- "max:xg", "ptp:x:0.8:1", "at:0.5:x", "final:x", "stat:steps" -> the reduction
-- core.sweep takes, and its unit in the study's runs (kind.si: SI runs;
-- kind.closed: a closed loop).
local function parse_output(name, spec, t_end, fn, kind)
  local what = fmt("%s: outputs.%s = %s", fn, name, show(spec))
  if type(spec) ~= "string" then bad("%s: expected %s", what, OUTPUT_RULE) end
  local p = split(spec)
  local op = p[1]
  local function time(s, label)
    local v = tonumber(s)
    if not v or v ~= v or v < 0 or v == math.huge then
      bad("%s: %s %s is not a finite time >= 0", what, label, show(s))
    end
    if type(t_end) == "number" and v > t_end then
      bad("%s: %s = %s is after t_end = %s", what, label, s, tostring(t_end))
    end
    return v + 0.0
  end
  local function column(c)
    local row = COLUMN[c]
    -- a set with axes: "<axis>.<column>" (the core checks axis and scope)
    local axis, rest
    if type(c) == "string" then axis, rest = c:match("^([%a_][%w_]*)%.(.+)$") end
    if not row and kind.axes and kind.axes[axis] then row = COLUMN[rest] end
    if not row then bad("%s: unknown column %s (see hyd.columns)", what, show(c)) end
    if (row.when == "si" and not kind.si) or (row.when == "closed_loop" and not kind.closed) then
      bad("%s: column %s appears only in %s runs", what, show(c), row.when == "si" and "SI" or "closed-loop")
    end
    return c
  end
  local function unit(c)
    local row = COLUMN[c] or COLUMN[c:match("^[^.]+%.(.+)$")]
    return kind.si and row.si_unit or row.unit
  end
  if op == "stat" then
    if #p ~= 2 or not STAT[p[2]] then
      bad("%s: expected stat:NAME with NAME one of %s", what, table.concat(core.stat_names, " "))
    end
    return { op = "stat", col = p[2] }, "-"
  elseif op == "at" then
    if #p ~= 3 then bad("%s: expected at:T:column", what) end
    local col = column(p[3])
    return { op = "at", col = col, t0 = time(p[2], "T") }, unit(col)
  elseif op == "final" then
    if #p ~= 2 then bad("%s: expected final:column", what) end
    return { op = "final", col = column(p[2]) }, unit(p[2])
  elseif WINDOWED[op] then
    if #p ~= 2 and #p ~= 4 then bad("%s: expected %s:column or %s:column:t0:t1", what, op, op) end
    local col = column(p[2])
    local r = { op = op, col = col }
    if #p == 4 then
      r.t0, r.t1 = time(p[3], "t0"), time(p[4], "t1")
      if r.t0 > r.t1 then bad("%s: the window's t0 is after its t1", what) end
    end
    return r, unit((op == "tmax" or op == "tmin") and "t" or col)
  end
  bad("%s: unknown reduction %s; expected %s", what, show(op), OUTPUT_RULE)
end

-- --- the options of a run ------------------------------------------------------------

local COMMON_KEYS = { "params", "command", "reference", "controller", "t_end", "output_dt", "solver", "outputs", "workers",
  "shard", "progress", "chunk", "load_force", "load_torque" }
local SWEEP_KEYS = set_of(COMMON_KEYS); SWEEP_KEYS.vary = true; SWEEP_KEYS.zip = true
local MC_KEYS = set_of(COMMON_KEYS); MC_KEYS.samples = true; MC_KEYS.seed = true; MC_KEYS.draw = true

local function check_shard(shard, what)
  if shard == nil then return nil end
  if type(shard) ~= "table" or math.type(shard[1]) ~= "integer" or math.type(shard[2]) ~= "integer"
      or shard[2] < 1 or shard[1] < 1 or shard[1] > shard[2] then
    bad("%s: shard = %s: expected { K, N } with integers 1 <= K <= N", what,
      type(shard) == "table" and fmt("{ %s, %s }", tostring(shard[1]), tostring(shard[2])) or show(shard))
  end
  return { shard[1], shard[2] }
end

local function check_int(v, what, name, lo)
  if v == nil then return nil end
  local iv = math.tointeger(v)
  if not iv or iv < lo then bad("%s: %s = %s: expected an integer >= %d", what, name, show(v), lo) end
  return iv
end

return { bad = bad, entry = entry, show = show, check_keys = check_keys, set_of = set_of,
  UNIT = UNIT, RESERVED = RESERVED, check_path = check_path, named_list = named_list,
  parse_output = parse_output, SWEEP_KEYS = SWEEP_KEYS, MC_KEYS = MC_KEYS,
  check_shard = check_shard, check_int = check_int }
