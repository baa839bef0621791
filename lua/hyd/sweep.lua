-- hyd.sweep: design studies. A parameter sweep (the full factorial of lists of
-- values, or the lists zipped) or a Monte Carlo study (seeded draws) of one
-- scenario, each run reduced to a few numbers, all runs done by the C core on
-- worker threads (src/sim/sweep.c). Results are a study: rows of the varied
-- values and the outputs, with status and message per row, CSV output, and
-- sharding (K-th of N disjoint slices, merged back by merge()).
--
--   local sweep = require("hyd.sweep")          -- also hyd.sweep, hyd.montecarlo, hyd.dist
--   local st = sweep{ params = p, vary = { ["valve.bandwidth_hz"] = { 10, 25, 50 } },
--                     command = sig, t_end = 1, outputs = { peak = "max:xg" }, workers = 2 }
--   st:write_csv("out/study.csv")
--
-- Design: vary = { [path] = values } (paths sorted) or { { path, values }, ... }
-- (in that order); the first path is the outer loop, the last varies fastest.
-- Paths are section.key of hyd.params.schema; valve.tau and valve.bandwidth_hz
-- replace each other (as hyd.merge). montecarlo{ samples, seed = 1, draw = {
-- [path] = hyd.dist.uniform(lo, hi) | normal(mu, sigma) | lognormal(mu, sigma) |
-- choice{...} } }: draw j of sample i is a pure function of (seed, i, j), so the
-- values do not depend on workers, chunks or shards.
--
-- Outputs (name = spec, or { { name, spec }, ... }): "max:col", "min:col",
-- "absmax:col", "ptp:col" (max - min), "mean:col", "rms:col", "tmax:col" / "tmin:col"
-- (time of the extreme), each also over a window "op:col:t0:t1"; "final:col",
-- "at:T:col" (as run:at); "stat:name" (run.stats: steps, rhs_evals, events, ...).
-- Every value equals what the same run done with sys:simulate gives, exactly.
--
-- Units: on an SI set (params.units = "si") the varied and drawn values are SI,
-- and the outputs are in the units of an SI run (the C column table's); each row's
-- set is converted to inch-lbf once, as hyd.system converts it.
--
-- Runs: the command, load_force (a motor's load_torque), t_end, output_dt and solver options are
-- sys:simulate's and shared by every run. A signal command runs on `workers` threads (default: the
-- CPUs online); a Lua function command runs one run after another on the calling
-- thread, since only it may call into Lua (study.note says so). Each row is ok or
-- failed with its message: an invalid parameter set ("hyd.system: ..."), a solver
-- failure (run.message's words), an error in a command function. A failure never
-- stops the sweep. Progress (runs, rate, time left) goes to stderr when it is a
-- terminal; progress = true also prints it to a file or pipe, a line each ~10 % of
-- the runs; progress = false silences it.
--
-- This file expands the design, builds and validates each parameter set, and
-- turns core.sweep's results into rows, a chunk of sets at a time (memory stays
-- bounded). Misuse (an unknown option, parameter path or column, a bad output
-- spec) raises before any run.
local core = require("hyd.core")
local params = require("hyd.params")
local options = require("hyd.options")

local M = {}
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

local hyd_paths = require("hyd.paths")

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

-- --- the counter-based generator ----------------------------------------------------------

-- SplitMix64's finaliser (Lua integers wrap on overflow). A draw is a pure function
-- of (seed, sample, variable, k): no stream is consumed, so the values do not depend
-- on how many workers or shards share the samples.
local GOLDEN = 0x9e3779b97f4a7c15
local function mix(z)
  z = (z ~ (z >> 30)) * 0xbf58476d1ce4e5b9
  z = (z ~ (z >> 27)) * 0x94d049bb133111eb
  return z ~ (z >> 31)
end

-- Uniform on (0, 1): 53 random bits, never 0 or 1.
function M.uniform01(seed, i, j, k)
  local h = mix(seed + GOLDEN)
  h = mix(h + i + GOLDEN)
  h = mix(h + j + GOLDEN)
  h = mix(h + (k or 0) + GOLDEN)
  return ((h >> 11) + 0.5) * 2.0 ^ -53
end

-- --- distributions ---------------------------------------------------------------------------

local Dist = {}
Dist.__index = Dist
Dist.__tostring = function(d) return d.text end

local function finite(v) return type(v) == "number" and v == v and v ~= math.huge and v ~= -math.huge end

M.dist = {}

-- Uniform on [lo, hi).
function M.dist.uniform(lo, hi)
  if not (finite(lo) and finite(hi) and lo < hi) then
    error(fmt("hyd.dist.uniform(%s, %s): expected finite lo < hi", show(lo), show(hi)), 2)
  end
  return setmetatable({ kind = "uniform", text = fmt("uniform(%s, %s)", lo, hi),
    sample = function(_, u) return lo + (hi - lo) * u end }, Dist)
end

local function gauss(u1, u2) return math.sqrt(-2 * math.log(u1)) * math.cos(2 * math.pi * u2) end

-- Normal with mean mu and standard deviation sigma (Box-Muller on two draws).
function M.dist.normal(mu, sigma)
  if not (finite(mu) and finite(sigma) and sigma >= 0) then
    error(fmt("hyd.dist.normal(%s, %s): expected a finite mean and sigma >= 0", show(mu), show(sigma)), 2)
  end
  return setmetatable({ kind = "normal", text = fmt("normal(%s, %s)", mu, sigma),
    sample = function(_, u1, u2) return mu + sigma * gauss(u1, u2) end }, Dist)
end

-- exp(X) with X normal(mu, sigma): mu and sigma are those of the logarithm (the
-- median is exp(mu)).
function M.dist.lognormal(mu, sigma)
  if not (finite(mu) and finite(sigma) and sigma >= 0) then
    error(fmt("hyd.dist.lognormal(%s, %s): expected a finite mu and sigma >= 0 (of the log)",
      show(mu), show(sigma)), 2)
  end
  return setmetatable({ kind = "lognormal", text = fmt("lognormal(%s, %s)", mu, sigma),
    sample = function(_, u1, u2) return math.exp(mu + sigma * gauss(u1, u2)) end }, Dist)
end

-- One of the listed values, each equally likely.
function M.dist.choice(list)
  if type(list) ~= "table" or #list == 0 then
    error("hyd.dist.choice(list): expected a non-empty array of values", 2)
  end
  local copy = { table.unpack(list) }
  return setmetatable({ kind = "choice", text = fmt("choice(%d values)", #copy),
    sample = function(_, u) return copy[math.floor(u * #copy) + 1] end }, Dist)
end

-- --- studies ------------------------------------------------------------------------------------

local Study = {}
Study.__index = Study

local function new_study(columns, units, rows, meta)
  local st = setmetatable(meta or {}, Study)
  st._columns, st._units, st.rows = columns, units, rows
  local failed = 0
  for _, r in ipairs(rows) do if r.status ~= "ok" then failed = failed + 1 end end
  st.n, st.failed = #rows, failed
  return st
end

Study.__len = function(st) return #st.rows end
Study.__tostring = function(st)
  return fmt("hyd.Study (%d rows, %d failed%s)", #st.rows, st.failed,
    st.shard and fmt(", shard %d/%d", st.shard[1], st.shard[2]) or "")
end

--- The column names: i, the varied parameters, the outputs, status, message.
function Study:columns()
  return { table.unpack(self._columns) }
end

function Study:unit(name)
  return self._units[name]
end

local function has_column(st, name, what)
  for _, c in ipairs(st._columns) do if c == name then return end end
  error(fmt("study:%s: unknown column %s (see study:columns())", what, show(name)), 3)
end

--- A column as an array, one entry per row: numbers (NaN where a row has none,
--- e.g. a failed run's outputs) or, for text columns, strings ("" for none).
function Study:get(name)
  has_column(self, name, "get")
  local text = name == "status" or name == "message"
  for _, r in ipairs(self.rows) do if type(r[name]) == "string" then text = true end end
  local out = {}
  for k, r in ipairs(self.rows) do
    local v = r[name]
    if text then out[k] = v == nil and "" or tostring(v)
    else out[k] = v == nil and 0 / 0 or v end
  end
  return out
end

--- The rows for which f(row) is true, or (a table) whose columns equal its values,
--- as a study of their own (for plotting one series per value, say).
function Study:where(f)
  local test = f
  if type(f) == "table" then
    test = function(r)
      for k, v in pairs(f) do if r[k] ~= v then return false end end
      return true
    end
  elseif type(f) ~= "function" then
    error("study:where: expected a function(row) or a table of column values, got " .. type(f), 2)
  end
  local rows = {}
  for _, r in ipairs(self.rows) do if test(r) then rows[#rows + 1] = r end end
  local meta = {}
  for k, v in pairs(self) do
    -- a selection of a shard's rows is no longer the shard: no digest, no shard record
    if k ~= "rows" and k ~= "_columns" and k ~= "_units" and k ~= "n" and k ~= "failed" and k ~= "digest" then
      meta[k] = v
    end
  end
  return new_study(self._columns, self._units, rows, meta)
end

--- The distinct values of a column, in order of first appearance.
function Study:values(name)
  has_column(self, name, "values")
  local out, seen = {}, {}
  for _, r in ipairs(self.rows) do
    local v = r[name]
    if v ~= nil and not seen[v] then seen[v] = true; out[#out + 1] = v end
  end
  return out
end

-- --- CSV ------------------------------------------------------------------------------------------

-- Shortest decimal that reads back as v; integers as integers (core.fmt, the one
-- formatter). Written, read and written again, a study's CSV is the same bytes
-- (merge relies on it).
local number_text = core.fmt

local function field_text(v)
  if v == nil then return "" end
  if type(v) == "number" then return number_text(v) end
  local s = tostring(v)
  if s == "" or s:find('[,"\r\n]') or s:find("^%s") or s:find("%s$") or tonumber(s) then
    return '"' .. s:gsub('"', '""') .. '"'
  end
  return s
end

-- --- shards: what each one records, so merge can count ------------------------------------------

-- A 64-bit FNV-1a digest of s, as 16 hex digits (Lua integers wrap like uint64).
local function fnv1a(s)
  local h = -3750763034362895579   -- 0xcbf29ce484222325
  for k = 1, #s do h = (h ~ s:byte(k)) * 1099511628211 end
  return fmt("%016x", h)
end

-- A canonical text of a study's definition: tables with sorted keys, numbers that
-- round-trip, signals as their expression (tostring); a Lua function has no text
-- but its kind, so two studies differing only in a function command digest alike.
local function canon(v, out)
  local t = type(v)
  if t == "table" and getmetatable(v) == nil then
    local keys = {}
    for k in pairs(v) do keys[#keys + 1] = k end
    table.sort(keys, function(a, b)
      local ta, tb = type(a), type(b)
      if ta ~= tb then return ta < tb end
      return a < b
    end)
    out[#out + 1] = "{"
    for _, k in ipairs(keys) do canon(k, out); out[#out + 1] = "="; canon(v[k], out); out[#out + 1] = ";" end
    out[#out + 1] = "}"
  elseif t == "number" then out[#out + 1] = number_text(v)
  elseif t == "string" then out[#out + 1] = fmt("%q", v)
  elseif t == "function" then out[#out + 1] = "function"
  else out[#out + 1] = t .. ":" .. tostring(v) end
  return out
end

local function digest_of(definition)
  return fnv1a(table.concat(canon(definition, {})))
end

-- A shard's CSV carries its record in the unit of the i column (the header is all
-- a cut file is sure to keep): "i [shard 2/8; 1000 rows; study 5f1c0e9ab2d34c77]".
-- The unsharded study and the merged one have "i [-]".
local function shard_record(st)
  return fmt("shard %d/%d; %d rows; study %s", st.shard[1], st.shard[2], st.total, st.digest)
end

local function parse_record(unit)
  local k, n, total, digest = tostring(unit):match("^shard (%d+)/(%d+); (%d+) rows; study (%x+)$")
  if not k then return nil end
  return { k = math.tointeger(k), n = math.tointeger(n), total = math.tointeger(total), digest = digest }
end

local function csv_text(st)
  local lines, head = {}, {}
  for k, c in ipairs(st._columns) do
    local unit = st._units[c] or "-"
    if c == "i" and st.shard and st.digest then unit = shard_record(st) end
    head[k] = fmt("%s [%s]", c, unit)
  end
  lines[1] = table.concat(head, ",")
  for _, r in ipairs(st.rows) do
    local f = {}
    for k, c in ipairs(st._columns) do f[k] = field_text(r[c]) end
    lines[#lines + 1] = table.concat(f, ",")
  end
  return table.concat(lines, "\n") .. "\n"
end

--- Writes the study: a header of `name [unit]` fields, one line per row, through
--- the one writer (atomic for a regular file): true, or nil, "path: reason".
function Study:write_csv(path)
  if type(path) ~= "string" then error("study:write_csv: path must be a non-empty string", 2) end
  return core.write_file(path, csv_text(self), "study:write_csv")
end

-- RFC 4180 records: quoted fields may hold commas, quotes and newlines.
local function parse_csv(s, path)
  local records, rec, i, n = {}, {}, 1, #s
  while i <= n do
    local c = s:sub(i, i)
    local value
    if c == '"' then
      local parts, j = {}, i + 1
      while true do
        local q = s:find('"', j, true)
        if not q then error(fmt("hyd.sweep.read_csv: '%s': unterminated quoted field", path), 0) end
        parts[#parts + 1] = s:sub(j, q - 1)
        if s:sub(q + 1, q + 1) == '"' then
          parts[#parts + 1] = '"'
          j = q + 2
        else
          i = q + 1
          break
        end
      end
      value = { quoted = table.concat(parts) }
    else
      local e = s:find("[,\n]", i) or n + 1
      value = s:sub(i, e - 1):gsub("\r$", "")
      i = e
    end
    rec[#rec + 1] = value
    local sep = s:sub(i, i)
    if sep == "," then
      i = i + 1
      if i > n then rec[#rec + 1] = "" end
    elseif sep == "\n" or sep == "" then
      records[#records + 1] = rec
      rec = {}
      i = i + 1
    else
      error(fmt("hyd.sweep.read_csv: '%s': unexpected %q after a quoted field", path, sep), 0)
    end
  end
  if #rec > 0 then records[#records + 1] = rec end
  return records
end

M.parse_csv = parse_csv   -- hyd.fit reads its data files with it

local function field_value(v)
  if type(v) == "table" then return v.quoted end
  if v == "" then return nil end
  if v == "nan" or v == "-nan" then return 0 / 0 end
  if v == "inf" then return math.huge end
  if v == "-inf" then return -math.huge end
  if v == "-0" then return -0.0 end
  local x = tonumber(v)
  if x ~= nil then return x end
  return v
end

--- Reads a study's CSV back (rows with numbers and strings; units from the header).
function M.read_csv(path)
  if type(path) == "string" and path:find("\0", 1, true) then   -- io.open would read its first part
    error("hyd.sweep.read_csv: path must be a string without NUL bytes", 2)
  end
  local f, err = io.open(path, "rb")
  if not f then error(fmt("hyd.sweep.read_csv: cannot read '%s': %s", tostring(path), err), 2) end
  local s, rerr = f:read("a")
  f:close()
  if not s then error(fmt("hyd.sweep.read_csv: cannot read '%s': %s", tostring(path), tostring(rerr)), 2) end
  s = s:gsub("^\239\187\191", "")   -- a UTF-8 byte order mark
  local recs = parse_csv(s, path)
  if #recs == 0 then error(fmt("hyd.sweep.read_csv: '%s' is empty", path), 2) end
  local columns, units = {}, {}
  for k, h in ipairs(recs[1]) do
    h = type(h) == "table" and h.quoted or h
    local name, unit = h:match("^(.-) %[(.*)%]$")
    if not name then error(fmt("hyd.sweep.read_csv: '%s': header field %s is not 'name [unit]'", path, show(h)), 2) end
    columns[k], units[name] = name, unit
  end
  if columns[1] ~= "i" then error(fmt("hyd.sweep.read_csv: '%s' is not a study (no i column first)", path), 2) end
  local rows = {}
  for r = 2, #recs do
    local rec = recs[r]
    if #rec ~= #columns then
      error(fmt("hyd.sweep.read_csv: '%s' line %d has %d fields, the header %d", path, r, #rec, #columns), 2)
    end
    local row = {}
    for k, c in ipairs(columns) do row[c] = field_value(rec[k]) end
    if math.type(row.i) ~= "integer" then
      error(fmt("hyd.sweep.read_csv: '%s' line %d: i is not an integer", path, r), 2)
    end
    rows[#rows + 1] = row
  end
  return new_study(columns, units, rows, { header = recs[1] })
end

-- Row indices as a short list: "i = 3, 11, 19 and 122 more".
local function list_rows(ids)
  local shown = {}
  for k = 1, math.min(#ids, 8) do shown[k] = tostring(ids[k]) end
  local more = #ids > 8 and fmt(" and %d more", #ids - 8) or ""
  return fmt("i = %s%s", table.concat(shown, ", "), more)
end

--- Joins shard files (any order) into the unsharded study. Each shard records
--- (shard_record) which slice K/N it is of how many rows of which study (the
--- digest of its definition); merge refuses files of different studies, a shard
--- given twice or left out, a shard missing rows or holding rows not its own,
--- naming the rows. Writes out when given; returns the study.
function M.merge(paths, out)
  if type(paths) ~= "table" or #paths == 0 then error("hyd.sweep.merge: expected a non-empty array of CSV paths", 2) end
  local all, from, columns, head, first = {}, {}, nil, nil, nil
  local units
  local given = {}
  for _, path in ipairs(paths) do
    local st = M.read_csv(path)
    local rec = parse_record(st._units.i)
    if not rec then
      error(fmt("hyd.sweep.merge: '%s' is not a shard: its i column has no shard record " ..
        "(\"i [shard K/N; T rows; study D]\"), found \"i [%s]\"", path, tostring(st._units.i)), 2)
    end
    local h = table.concat(st:columns(), ",")
    for _, c in ipairs(st._columns) do
      if c ~= "i" then h = h .. "|" .. tostring(st._units[c]) end
    end
    if not head then
      head, columns, first = h, st._columns, { path = path, rec = rec }
      units = {}
      for c, u in pairs(st._units) do units[c] = u end
      units.i = "-"
    elseif rec.digest ~= first.rec.digest or rec.n ~= first.rec.n or rec.total ~= first.rec.total then
      error(fmt("hyd.sweep.merge: '%s' (shard %d/%d of %d rows, study %s) and '%s' (shard %d/%d of " ..
        "%d rows, study %s) are not shards of one study", first.path, first.rec.k, first.rec.n,
        first.rec.total, first.rec.digest, path, rec.k, rec.n, rec.total, rec.digest), 2)
    elseif h ~= head then
      error(fmt("hyd.sweep.merge: '%s' has other columns than '%s'", path, first.path), 2)
    end
    if rec.k < 1 or rec.k > rec.n then
      error(fmt("hyd.sweep.merge: '%s': shard %d/%d is not a shard", path, rec.k, rec.n), 2)
    end
    if given[rec.k] then
      error(fmt("hyd.sweep.merge: shard %d/%d is given twice: '%s' and '%s'", rec.k, rec.n, given[rec.k], path), 2)
    end
    given[rec.k] = path
    local mine = {}
    for _, r in ipairs(st.rows) do
      if r.i < 1 or r.i > rec.total or (r.i - rec.k) % rec.n ~= 0 then
        error(fmt("hyd.sweep.merge: '%s' (shard %d/%d of %d rows) holds row i = %d, which is not its own",
          path, rec.k, rec.n, rec.total, r.i), 2)
      end
      if from[r.i] then
        error(fmt("hyd.sweep.merge: row i = %d is twice in '%s'", r.i, path), 2)
      end
      from[r.i], mine[r.i] = path, true
      all[#all + 1] = r
    end
    local missing = {}
    for i = rec.k, rec.total, rec.n do if not mine[i] then missing[#missing + 1] = i end end
    if #missing > 0 then
      error(fmt("hyd.sweep.merge: '%s' (shard %d/%d) lacks %d of its %d rows: %s (a cut or unfinished file?)",
        path, rec.k, rec.n, #missing, #missing + #st.rows, list_rows(missing)), 2)
    end
  end
  local rec = first.rec
  local absent, lost = {}, {}
  for k = 1, rec.n do
    if not given[k] then
      absent[#absent + 1] = fmt("%d/%d", k, rec.n)
      for i = k, rec.total, rec.n do lost[#lost + 1] = i end
    end
  end
  if #lost > 0 then
    table.sort(lost)
    error(fmt("hyd.sweep.merge: shard%s %s of study %s %s missing: %d of %d rows absent, %s",
      #absent > 1 and "s" or "", table.concat(absent, ", "), rec.digest, #absent > 1 and "are" or "is",
      #lost, rec.total, list_rows(lost)), 2)
  end
  table.sort(all, function(a, b) return a.i < b.i end)
  local st = new_study(columns, units, all)
  if out then
    local ok, err = core.write_file(out, csv_text(st), "hyd.sweep.merge")
    if not ok then error("hyd.sweep.merge: " .. err, 2) end
  end
  return st
end

-- --- running ------------------------------------------------------------------------------------------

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

local function U() return require("hyd.units") end

-- The set core.sweep runs for row set p: p itself, or an SI set converted to the
-- core's inch-lbf units as hyd.system converts it; nil and the message of
-- hyd.system when it is invalid.
local function core_set(p, si)
  local ip = p
  if si then
    ip = U().params_from_si(p)
    ip.units = nil
  end
  if ip.axes ~= nil then   -- the axes' complete sets, in the axes' order (lua/hyd/axes.lua)
    local names, sets = require("hyd.axes").check(ip)
    if not names then return nil, sets end
    return sets
  end
  local valid, msg = params.validate(ip)
  if not valid then return nil, si and U().si_message(msg, p) or msg end
  return ip
end

M.core_set = core_set   -- for hyd.fit, which runs its sets through core.sweep too

-- core.sweep(sets, copts): res, info, or nil and the message of its checks of
-- the inputs (command, load_force, solver, controller: sys:simulate's readers),
-- which are the study's misuse. Called through pcall, so the message carries no
-- location in this file, and worded under the study's name (what) for the caller
-- to raise at its own caller. Other errors (memory) pass unchanged.
local function run_core(sets, copts, what)
  local ok, res, info = pcall(core.sweep, sets, copts)
  if ok then return res, info end
  if type(res) ~= "string" then error(res, 0) end
  return nil, what .. ": " .. res:gsub("^hyd%.sweep: ", "", 1):gsub("^simulate: ", "", 1)
end

M.run_core = run_core   -- hyd.fit's runs, likewise

-- The part of hyd.sweep and hyd.montecarlo after the design: names (columns of the
-- varied values), n (rows in all), value(i) (the values of row i).
local function run_design(o, what, design, meta)
  local base = o.params
  if base == nil then base = require("hyd.presets").tm101644() end
  if type(base) ~= "table" then bad("%s: params must be a parameter table, got %s", what, type(base)) end
  -- several axes on one supply (lua/hyd/axes.lua): each row's set goes to the core
  -- as its axes' complete sets; command, reference, controller and load_force by
  -- axis name, which the core reads as sys:simulate reads them
  local axis_names = require("hyd.axes").names(base)
  if base.axes ~= nil and not axis_names then
    local ok, msg = params.validate(base)
    bad("%s: params: %s", what, ok and "bad axes" or msg)
  end
  -- A study on an SI set (units = "si") takes its varied values in SI, and its
  -- runs report in SI as those of hyd.system on the set would: each row's set is
  -- converted once, as hyd.system converts it, and the C core shows the columns
  -- with the column table's factors.
  local si = base.units == "si"
  if si then
    base = params.copy(base)
  elseif base.units ~= nil and base.units ~= "in-lbf" then
    bad("%s: params.units = %s: expected \"si\" or \"in-lbf\" (or no units)", what, show(base.units))
  elseif base.units == "in-lbf" then
    base = params.copy(base)
    base.units = nil
  end
  if o.command == nil and o.controller == nil then
    bad("%s: command is required (a signal, number or function), or reference and controller", what)
  end
  local workers = check_int(o.workers, what, "workers", 1) or core.cpu_count()
  local shard = check_shard(o.shard, what)
  local chunk = check_int(o.chunk, what, "chunk", 1) or math.max(256, 64 * workers)
  if o.progress ~= nil and type(o.progress) ~= "boolean" then
    bad("%s: progress must be a boolean, got %s", what, type(o.progress))
  end
  if o.t_end ~= nil and type(o.t_end) ~= "number" then bad("%s: t_end must be a number, got %s", what, type(o.t_end)) end
  local t_end = o.t_end or 1.0

  local out_names, out_specs = named_list(o.outputs or {}, what .. ": outputs")
  local reductions, columns, units = {}, { "i" }, { i = "-", status = "-", message = "-" }
  local taken = {}
  local msg = hyd_paths.check_controller(design.names, o.controller, what, base)
  if msg then bad("%s", msg) end
  local vary_ctl = false
  for _, name in ipairs(design.names) do
    columns[#columns + 1] = name
    if hyd_paths.controller_of(name) ~= nil then
      units[name] = hyd_paths.controller_unit(name, si)
      vary_ctl = true
    else
      -- a field the set has not: refused here, not row by row
      local pmsg = hyd_paths.check_param(base, name, what)
      if pmsg then bad("%s", pmsg) end
      local sec, key = hyd_paths.field_of(name)   -- "axes.aileron.actuator.bore": actuator, bore
      units[name] = si and U().param_unit(sec, key, "si") or UNIT[sec .. "." .. key]
    end
    taken[name] = true
  end
  local kind = { si = si, closed = o.controller ~= nil }
  if axis_names then
    kind.axes = {}
    for _, a in ipairs(axis_names) do kind.axes[a] = true end
  end
  for k, name in ipairs(out_names) do
    if RESERVED[name] or taken[name] then bad("%s: outputs.%s: the name is taken by a column", what, name) end
    taken[name] = true
    local r, unit = parse_output(name, out_specs[k], t_end, what, kind)
    reductions[k] = r
    columns[#columns + 1] = name
    units[name] = unit
  end
  columns[#columns + 1] = "status"
  columns[#columns + 1] = "message"

  -- The rows this process runs: all, or every N-th from the K-th.
  local ids = {}
  local first, step = 1, 1
  if shard then first, step = shard[1], shard[2] end
  for i = first, design.n, step do ids[#ids + 1] = i end

  local copts = { command = o.command, reference = o.reference, controller = o.controller, load_force = o.load_force,
                  load_torque = o.load_torque,
                  t_end = o.t_end, output_dt = o.output_dt, solver = o.solver,
                  outputs = reductions, workers = workers, units = si and "si" or nil, axes = axis_names }
  local rows, elapsed, used, note = {}, 0.0, 1, nil
  local printed = 0   -- tenths of progress lines printed (progress = true, no terminal)
  local start = 1
  repeat
    local sets, map, ctls = {}, {}, vary_ctl and {} or nil
    for idx = start, math.min(start + chunk - 1, #ids) do
      local i = ids[idx]
      local vals = design.value(i)
      local row = { i = i }
      for j, name in ipairs(design.names) do row[name] = vals[j] end
      local p = hyd_paths.params(base, design.names, vals)
      local ok, valid, err = pcall(core_set, p, si)
      if not ok then valid, err = nil, tostring(valid) end
      local ctl
      if valid and vary_ctl then
        -- the row's own PID: the C constructor refuses a bad gain, failing the row
        local built, c = pcall(hyd_paths.controller, o.controller, design.names, vals)
        if built then ctl = c else valid, err = nil, tostring(c) end
      elseif not valid then
        err = "hyd.system: " .. tostring(err)
      end
      if valid then
        sets[#sets + 1] = valid
        map[#map + 1] = row
        if ctls then ctls[#ctls + 1] = ctl end
      else
        row.status, row.message = "failed", err
      end
      rows[#rows + 1] = row
    end
    copts.controllers = ctls
    if o.progress ~= false then
      -- invalid rows of this chunk count as done: C reports the valid ones
      local nchunk = math.min(start + chunk - 1, #ids) - start + 1
      -- progress = true asked for: lines (one per ~10 %) when stderr is no terminal
      copts.progress = { before = start - 1 + nchunk - #sets, total = #ids, elapsed = elapsed,
        lines = o.progress == true, printed = printed }
    end
    local res, info = run_core(sets, copts, what)
    if not res then bad("%s", info) end
    for k, r in ipairs(res) do
      local row = map[k]
      row.status = r.status
      if r.status == "ok" then
        for j, name in ipairs(out_names) do row[name] = r[j] end
      else
        row.message = r.message
      end
    end
    elapsed = elapsed + info.elapsed
    printed = info.printed or printed
    used = math.max(used, info.workers)
    note = note or info.note
    start = start + chunk
  until start > #ids

  meta.workers, meta.elapsed, meta.note, meta.shard, meta.total = used, elapsed, note, shard, design.n
  -- what makes two runs of the script the same study: every shard records it. Every
  -- option that changes a row is in (a key per input, so that a value cannot pass
  -- for another input's); workers, chunk, shard and progress change none.
  meta.digest = digest_of({ what, design.names, design.n, design.definition, base, command = o.command,
    reference = o.reference, controller = o.controller, load_force = o.load_force,
    load_torque = o.load_torque, t_end = o.t_end,
    output_dt = o.output_dt, solver = o.solver, outputs = o.outputs })
  meta.outputs, meta.varied = out_names, design.names
  return new_study(columns, units, rows, meta)
end

local function sweep(o)
  local what = "hyd.sweep"
  if type(o) ~= "table" then bad("%s: expected a table of options, got %s", what, type(o)) end
  check_keys(o, SWEEP_KEYS, what)
  local names, lists = named_list(o.vary or {}, what .. ": vary")
  for k, name in ipairs(names) do
    check_path(name, what .. ": vary")
    local l = lists[k]
    if type(l) ~= "table" or #l == 0 then bad("%s: vary[%s]: expected a non-empty array of values", what, show(name)) end
  end
  local n
  if o.zip then
    n = #names > 0 and #lists[1] or 1
    for k, name in ipairs(names) do
      if #lists[k] ~= n then
        bad("%s: zip: vary[%s] has %d values, vary[%s] %d", what, show(name), #lists[k], show(names[1]), n)
      end
    end
  else
    n = 1
    for _, l in ipairs(lists) do n = n * #l end
  end
  local design = { names = names, n = n, definition = { lists = lists, zip = o.zip and true or false } }
  if o.zip then
    function design.value(i)
      local v = {}
      for k, l in ipairs(lists) do v[k] = l[i] end
      return v
    end
  else
    -- Row i in nested-loop order: the first name outermost, the last fastest.
    function design.value(i)
      local v, r = {}, i - 1
      for k = #lists, 1, -1 do
        local l = lists[k]
        v[k] = l[r % #l + 1]
        r = r // #l
      end
      return v
    end
  end
  return run_design(o, what, design, { kind = o.zip and "zip" or "factorial" })
end

local function montecarlo(o)
  local what = "hyd.montecarlo"
  if type(o) ~= "table" then bad("%s: expected a table of options, got %s", what, type(o)) end
  check_keys(o, MC_KEYS, what)
  local samples = check_int(o.samples, what, "samples", 1)
  if not samples then bad("%s: samples is required (an integer >= 1)", what) end
  local seed = o.seed == nil and 1 or math.tointeger(o.seed)
  if not seed then bad("%s: seed = %s: expected an integer", what, show(o.seed)) end
  local names, dists = named_list(o.draw or {}, what .. ": draw")
  if #names == 0 then bad("%s: draw is required: { [\"section.key\"] = hyd.dist.normal(mu, sigma), ... }", what) end
  for k, name in ipairs(names) do
    check_path(name, what .. ": draw")
    if getmetatable(dists[k]) ~= Dist then
      bad("%s: draw[%s]: expected a distribution (hyd.dist.uniform, normal, lognormal, choice), got %s",
        what, show(name), type(dists[k]))
    end
  end
  local design = { names = names, n = samples, definition = { seed = seed, draw = dists } }
  function design.value(i)
    local v = {}
    for j, d in ipairs(dists) do
      v[j] = d:sample(M.uniform01(seed, i, j, 0), M.uniform01(seed, i, j, 1))
    end
    return v
  end
  return run_design(o, what, design, { kind = "montecarlo", seed = seed })
end

--- sweep{ params =, vary = { [path] = { values } } | { { path, { values } }, ... },
---   zip = false, command =, t_end =, output_dt =, solver =, outputs = { name = "max:xg" },
---   workers = cpu count, shard = { K, N }, progress = true, chunk = n } -> study
function M.sweep(o)
  local st = entry(sweep, o)   -- not a tail call: error levels
  return st
end

--- montecarlo{ params =, samples = n, seed = 1, draw = { [path] = hyd.dist.* }, ... } -> study
function M.montecarlo(o)
  local st = entry(montecarlo, o)
  return st
end

-- --- scripts: --shard K/N and friends ------------------------------------------------------------

M.USAGE = "options: --shard K/N, --workers N, --out DIR, --no-plot, --merge FILE..."

--- Options from a study script's arg: { shard = { K, N }, workers, out = "out",
--- plot = true, merge = { files } }. Raises (plain message) on a bad option.
function M.args(argv, usage)
  usage = usage or M.USAGE
  local o = { out = "out", plot = true }
  local i = 1
  argv = argv or {}
  while argv[i] do
    local a = argv[i]
    local key, inline = a:match("^(%-%-[%w-]+)=(.*)$")
    if key then a = key end
    local function value()
      if inline then return inline end
      i = i + 1
      if argv[i] == nil then error(a .. " needs a value; " .. usage, 0) end
      return argv[i]
    end
    if a == "--shard" then
      local v = value()
      local k, n = v:match("^(%d+)/(%d+)$")
      k, n = math.tointeger(tonumber(k)), math.tointeger(tonumber(n))
      if not k or n < 1 or k < 1 or k > n then
        error("--shard: expected K/N with 1 <= K <= N, got " .. v, 0)
      end
      o.shard = { k, n }
    elseif a == "--workers" then
      local v = value()
      o.workers = math.tointeger(tonumber(v))
      if not o.workers or o.workers < 1 then error("--workers: expected an integer >= 1, got " .. v, 0) end
    elseif a == "--out" then o.out = value()
    elseif a == "--no-plot" then o.plot = false
    elseif a == "--merge" then
      o.merge = {}
      for j = i + 1, #argv do o.merge[#o.merge + 1] = argv[j] end
      if #o.merge == 0 then error("--merge needs the shard files; " .. usage, 0) end
      break
    elseif a == "--help" or a == "-h" then io.write(usage, "\n"); os.exit(0)
    else options.flag_error(a, { "--shard", "--workers", "--out", "--no-plot", "--merge", "--help" }, usage) end
    i = i + 1
  end
  return o
end

--- "out/study.csv", { 2, 4 } -> "out/study.shard-2-of-4.csv" (the path itself without a shard).
function M.shard_path(path, shard)
  if not shard then return path end
  local stem, ext = path:match("^(.*)(%.[^./]*)$")
  if not stem then stem, ext = path, "" end
  return fmt("%s.shard-%d-of-%d%s", stem, shard[1], shard[2], ext)
end

M.Study = Study
-- st:stats(col [, opts]) and st:plot(path, opts): lua/hyd/study_stats.lua
local study_stats = require("hyd.study_stats")
Study.stats, Study.plot = study_stats.stats, study_stats.plot

return setmetatable(M, { __call = function(_, o)
  local st = entry(sweep, o)
  return st
end })
