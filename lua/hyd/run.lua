-- hyd.run: methods of hyd.Run written in Lua (added to core.Run, the method
-- table of src/lua/l_run.c), and hyd.Slice, the time window of a run.
--
--   run:summary([names]) -> { [name] = { min =, t_min =, max =, t_max =,
--                                        first =, last =, unit = }, ... }
--     The extremes of each column (all of run:columns(), or the listed names)
--     and the times they occur at (the first sample when a value repeats), the
--     first and last sampled values, and the unit. An empty run gives {}.
--
--   run:slice(t0, t1) -> hyd.Slice
--     The samples with t0 <= t <= t1, copied out of the run (the slice stays
--     valid after the run is closed). A slice has the run's read methods:
--     columns(), unit(name), get(name), at(t, name) (within the slice's own
--     first and last sample), max(name), min(name) (value, time), nrows() and
--     #slice, summary([names]), slice(t0, t1), write_csv(path [, names]) (same
--     format as the run's, written atomically), and the fields t0, t1 (the
--     window asked for), status and message (the run's).
local core = require("hyd.core")

local M = {}
local Run = core.Run

local function check_names(obj, names, fn)
  if names == nil then return obj:columns() end
  if type(names) ~= "table" then
    error(string.format("%s: names must be a list of column names, got %s", fn, type(names)), 4)
  end
  return names
end

local function summary(obj, names)
  names = check_names(obj, names, "run:summary")
  local out = {}
  if obj:nrows() == 0 then return out end
  for _, name in ipairs(names) do
    local mx, tmx = obj:max(name)
    local mn, tmn = obj:min(name)
    local col = obj:get(name)
    out[name] = { min = mn, t_min = tmn, max = mx, t_max = tmx,
                  first = col[1], last = col[#col], unit = obj:unit(name) }
  end
  return out
end

-- --- hyd.Slice ------------------------------------------------------------------

local Slice = {}
Slice.__index = Slice
Slice.__name = "hyd.Slice"
M.Slice = Slice

local function unknown(fn, name)
  error(string.format("slice:%s: unknown column '%s' (see slice:columns())", fn, tostring(name)), 4)
end

local function column(s, name, fn)
  local col = s._cols[name]
  if not col then unknown(fn, name) end
  return col
end

local function check_window(t0, t1, fn)
  for k, v in pairs { t0 = t0, t1 = t1 } do
    if type(v) ~= "number" or v ~= v then
      error(string.format("%s: %s must be a number, got %s", fn, k,
        type(v) == "number" and "nan" or type(v)), 3)
    end
  end
  if t0 > t1 then
    error(string.format("%s: t0 = %s must be <= t1 = %s", fn, tostring(t0), tostring(t1)), 3)
  end
end

-- cols: name -> full column; keeps rows i0..i1.
local function new_slice(names, units, cols, i0, i1, t0, t1, status, message)
  local s = setmetatable({ _names = names, _units = units, _cols = {}, _n = math.max(0, i1 - i0 + 1),
    t0 = t0, t1 = t1, status = status, message = message }, Slice)
  for _, name in ipairs(names) do
    local src, dst = cols[name], {}
    table.move(src, i0, i1, 1, dst)
    s._cols[name] = dst
  end
  return s
end

-- The first index with t[i] >= t0 and the last with t[i] <= t1 (t sorted).
local function window(t, t0, t1)
  local lo, hi = 1, #t + 1
  while lo < hi do
    local mid = (lo + hi) // 2
    if t[mid] < t0 then lo = mid + 1 else hi = mid end
  end
  local i0 = lo
  lo, hi = 0, #t
  while lo < hi do
    local mid = (lo + hi + 1) // 2
    if t[mid] <= t1 then lo = mid else hi = mid - 1 end
  end
  return i0, lo
end

function Slice:columns()
  return table.move(self._names, 1, #self._names, 1, {})
end

function Slice:unit(name)
  column(self, name, "unit")
  return self._units[name]
end

function Slice:get(name)
  local col = column(self, name, "get")
  return table.move(col, 1, #col, 1, {})
end

function Slice:nrows() return self._n end
Slice.__len = Slice.nrows

function Slice:at(t, name)
  local col = column(self, name, "at")
  local ts = self._cols.t
  if type(t) ~= "number" then error("slice:at: t must be a number, got " .. type(t), 2) end
  if self._n == 0 then error("slice:at: the slice has no samples", 2) end
  if not (t >= ts[1] and t <= ts[self._n]) then
    error(string.format("slice:at: t = %s is outside the slice's [%s, %s] s", tostring(t),
      tostring(ts[1]), tostring(ts[self._n])), 2)
  end
  local lo, hi = 1, self._n
  while hi - lo > 1 do
    local mid = (lo + hi) // 2
    if ts[mid] <= t then lo = mid else hi = mid end
  end
  if ts[hi] <= ts[lo] then return col[lo] end
  local w = (t - ts[lo]) / (ts[hi] - ts[lo])
  return (1 - w) * col[lo] + w * col[hi]
end

local function extreme(self, name, fn, sign)
  local col = column(self, name, fn)
  if self._n == 0 then error("slice:" .. fn .. ": the slice has no samples", 3) end
  local best = 1
  for i = 2, self._n do
    if sign * col[i] > sign * col[best] then best = i end
  end
  return col[best], self._cols.t[best]
end

function Slice:max(name) return extreme(self, name, "max", 1) end
function Slice:min(name) return extreme(self, name, "min", -1) end
function Slice:summary(names) return summary(self, names) end

function Slice:slice(t0, t1)
  check_window(t0, t1, "slice:slice")
  local i0, i1 = window(self._cols.t, t0, t1)
  return new_slice(self._names, self._units, self._cols, i0, i1, t0, t1, self.status, self.message)
end

-- Same format as run:write_csv (`name [unit]` header, core.fmt), through the same
-- writer: true, or nil, "path: reason" (core.write_file).
function Slice:write_csv(path, names)
  if type(path) ~= "string" or path == "" then
    error("slice:write_csv: path must be a non-empty string", 2)
  end
  names = names or self._names
  local cols = {}
  for i, name in ipairs(names) do cols[i] = column(self, name, "write_csv") end
  local head, lines, row = {}, {}, {}
  for i, name in ipairs(names) do head[i] = string.format("%s [%s]", name, self._units[name]) end
  lines[1] = table.concat(head, ",")
  for r = 1, self._n do
    for i = 1, #cols do row[i] = core.fmt(cols[i][r]) end
    lines[r + 1] = table.concat(row, ",", 1, #cols)
  end
  lines[#lines + 1] = ""
  return core.write_file(path, table.concat(lines, "\n"), "slice:write_csv")
end

function Slice:__tostring()
  return string.format("hyd.Slice (%d rows, t in [%s, %s] s)", self._n, tostring(self.t0),
    tostring(self.t1))
end

-- --- methods of hyd.Run ------------------------------------------------------------

function Run.summary(run, names)
  return summary(run, names)
end

function Run.slice(run, t0, t1)
  check_window(t0, t1, "run:slice")
  local names, units, cols = run:columns(), {}, {}
  for _, name in ipairs(names) do
    units[name] = run:unit(name)
    cols[name] = run:get(name)
  end
  local i0, i1 = window(cols.t, t0, t1)
  return new_slice(names, units, cols, i0, i1, t0, t1, run.status, run.message)
end

return M
