-- hyd.study_csv: a study's CSV: its text (study:write_csv), reading it back
-- (hyd.sweep.read_csv, and the RFC 4180 parser hyd.fit reads its data with), the
-- shard record each shard's file carries, and merging the shards' files
-- (hyd.sweep.merge). Loaded when first used.
local core = require("hyd.core")
local show = require("hyd.study_options").show
local new_study = require("hyd.study").new

local M = {}
local fmt = string.format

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

M.text = csv_text       -- study:write_csv
M.parse_csv = parse_csv   -- hyd.fit reads its data files with it

return M
