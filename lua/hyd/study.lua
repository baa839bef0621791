-- hyd.study: the study object (hyd.Study) that hyd.sweep, hyd.montecarlo,
-- hyd.sweep.read_csv and hyd.sweep.merge return: rows of the varied values and
-- the outputs, with status and message per row, and its methods. Writing it
-- (study:write_csv) is lua/hyd/study_csv.lua's, loaded when first used;
-- st:stats and st:plot are lua/hyd/study_stats.lua's.
local core = require("hyd.core")
local show = require("hyd.study_options").show

local fmt = string.format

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

--- Writes the study: a header of `name [unit]` fields, one line per row, through
--- the one writer (atomic for a regular file): true, or nil, "path: reason".
function Study:write_csv(path)
  if type(path) ~= "string" then error("study:write_csv: path must be a non-empty string", 2) end
  return core.write_file(path, require("hyd.study_csv").text(self), "study:write_csv")
end

-- st:stats(col [, opts]) and st:plot(path, opts): lua/hyd/study_stats.lua
local study_stats = require("hyd.study_stats")
Study.stats, Study.plot = study_stats.stats, study_stats.plot

return { Study = Study, new = new_study }
