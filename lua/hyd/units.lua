-- hyd.units: unit conversions with exact factors, and parameter sets in SI.
--
--   units.convert(v, from, to)   v in unit `from` expressed in unit `to`
--   units.factor(from, to)       the factor: convert(v, from, to) == v * factor
--   units.to_si(v, unit), units.from_si(v, unit)
--   units.dimension(unit)        "length", "force", ... or nil for an unknown unit
-- Units: length in, mm, cm, m, ft; force lbf, N, kN; pressure psi (psig, psia,
-- psid), Pa, kPa, bar, MPa; volume in3 (in^3), gal (US, 231 in^3), L, m3 (m^3);
-- flow in3/s (in^3/s), gpm, L/min (lpm), m3/s (m^3/s); mass lbm, kg. Exact:
-- 1 in = 0.0254 m, 1 lbm = 0.45359237 kg, 1 lbf = 1 lbm x 9.80665 m/s^2, and
-- every other factor is a product of those. Gauge, absolute and differential
-- pressures convert alike (a scale, no offset): psig -> Pa gauge.
--
-- Parameter sets. The core works in the listing's inch-lbf-second units; a set may
-- instead declare units = "si" (every field in coherent SI: m, N, Pa, m^3, m^3/s,
-- N s/m, ...; times in s, frequencies in Hz, the dimensionless fields and the two
-- gallon constants unchanged). hyd.system converts such a set at the edge, and its
-- runs come back in SI columns (m, m/s, Pa, m^3/s, N; the *g flows stay gal/min,
-- with *_lpm beside them in L/min).
--   units.params_to_si(p)    an inch-lbf set (as hyd.presets gives) as an SI set
--   units.params_from_si(p)  an SI set back in inch-lbf, without its units key
--   units.param_unit(section, key [, "si"])   a field's unit in either system
-- The gal and gpm fields (accumulator.volume, valve.rated_flow) convert with the
-- set's own constants.in3_per_gal and in3s_per_gpm, the gallon the core uses.
--
-- For compatibility, hyd.units.<column> is still the unit of an output column in
-- the inch-lbf core (hyd.units.x == "in"), as hyd.units was before; the table of
-- them is units.columns. units.column_unit(name [, "si"]) gives a column's unit in
-- either system and the factor an SI run shows it with (src/model/columns.c).
local core = require("hyd.core")

local M = {}

-- Exact definitions: the core's (src/model/units.h, as core.si_factors), and the
-- pound-mass, which only Lua converts.
local IN = core.si_factors.m_per_in
local LBF = core.si_factors.n_per_lbf
local LBM = 0.45359237
local PSI = core.si_factors.pa_per_psi
local IN3 = core.si_factors.m3_per_in3
local GAL = 231 * IN3

M.constants = { m_per_in = IN, n_per_lbf = LBF, kg_per_lbm = LBM, pa_per_psi = PSI,
  m3_per_in3 = IN3, m3_per_gal = GAL }

-- unit -> { dimension, SI per unit }
local UNITS = {}
local function def(dim, list)
  for name, f in pairs(list) do UNITS[name] = { dim, f } end
end
def("length", { m = 1, mm = 1e-3, cm = 1e-2, ["in"] = IN, ft = 12 * IN })
def("force", { N = 1, kN = 1e3, lbf = LBF })
def("pressure", { Pa = 1, kPa = 1e3, MPa = 1e6, bar = 1e5, psi = PSI, psig = PSI, psia = PSI, psid = PSI })
def("volume", { m3 = 1, ["m^3"] = 1, L = 1e-3, in3 = IN3, ["in^3"] = IN3, gal = GAL })
def("flow", { ["m3/s"] = 1, ["m^3/s"] = 1, ["L/min"] = 1e-3 / 60, lpm = 1e-3 / 60,
  ["in3/s"] = IN3, ["in^3/s"] = IN3, gpm = GAL / 60 })
def("mass", { kg = 1, lbm = LBM })

local function lookup(u, fn)
  local d = type(u) == "string" and UNITS[u]
  if not d then
    local names = {}
    for k in pairs(UNITS) do names[#names + 1] = k end
    table.sort(names)
    error(string.format("hyd.units.%s: unknown unit %s (known: %s)", fn,
      type(u) == "string" and string.format("%q", u) or type(u), table.concat(names, ", ")), 3)
  end
  return d
end

function M.dimension(u)
  local d = type(u) == "string" and UNITS[u]
  return d and d[1] or nil
end

function M.factor(from, to)
  local a, b = lookup(from, "factor"), lookup(to, "factor")
  if a[1] ~= b[1] then
    error(string.format("hyd.units.factor: cannot convert %s (%s) to %s (%s)", from, a[1], to, b[1]), 2)
  end
  return a[2] / b[2]
end

-- v * (SI per from) / (SI per to), skipping a division by 1 so that a conversion
-- to or from SI is a single rounding.
function M.convert(v, from, to)
  if type(v) ~= "number" then error("hyd.units.convert: value must be a number, got " .. type(v), 2) end
  local a, b = lookup(from, "convert"), lookup(to, "convert")
  if a[1] ~= b[1] then
    error(string.format("hyd.units.convert: cannot convert %s (%s) to %s (%s)", from, a[1], to, b[1]), 2)
  end
  if b[2] == 1 then return v * a[2] end
  if a[2] == 1 then return v / b[2] end
  return v * a[2] / b[2]
end

function M.to_si(v, u) return v * lookup(u, "to_si")[2] end
function M.from_si(v, u) return v / lookup(u, "from_si")[2] end

-- --- parameter sets ----------------------------------------------------------------

-- Each field's SI unit and factor (SI per unit of the field) come from the C
-- schema (row.si_unit, row.si_factor); the gal and gpm fields' factor is scaled by
-- the set's own gallon (row.si_per names the constant: in3_per_gal, in3s_per_gpm).
local function schema()
  return require("hyd.params").schema
end

-- unit -> { SI unit, SI factor [, field that scales the factor] }, from the schema.
local PARAM = {}
for _, row in ipairs(schema()) do
  PARAM[row.unit] = PARAM[row.unit] or { row.si_unit, row.si_factor, row.si_per }
end
M.param_units = PARAM

local function row_of(section, key)
  return require("hyd.params").field(section, key)
end

function M.param_unit(section, key, system)
  local row = row_of(section, key)
  if not row then error(string.format("hyd.units.param_unit: unknown parameter %s.%s", tostring(section), tostring(key)), 2) end
  if system == nil or system == "in-lbf" then return row.unit end
  if system ~= "si" then error("hyd.units.param_unit: system must be \"si\" or \"in-lbf\", got " .. tostring(system), 2) end
  return row.si_unit
end

-- SI per unit of field row in set p, or nil when the set's gallon constant that
-- scales it is no number (hyd.params.validate then names that constant).
local function factor_of(row, p)
  local f = row.si_factor
  if row.si_per then
    local s, k = row.si_per:match("^([^.]+)%.(.+)$")
    local k_of_set = type(p[s]) == "table" and p[s][k]
    if type(k_of_set) ~= "number" then return nil end
    f = k_of_set * f
  end
  return f
end

-- The double k units of least precision away from x (x finite, nonzero).
local function bump(x, k)
  local i = string.unpack("<i8", string.pack("<d", x))
  return (string.unpack("<d", string.pack("<i8", i + k)))
end

local function digits(x)
  for d = 1, 17 do
    if tonumber(string.format("%." .. d .. "g", x)) == x then return d end
  end
  return 17
end

-- SI value s back in inch-lbf: of the doubles v near s / f whose conversion v * f
-- gives s exactly, the one with the fewest significant digits. So a set typed in
-- inch-lbf (1000 psid, 0.0125 ...) comes back exactly as it was typed, and the
-- core integrates the same numbers bit for bit, where a plain s / f is off by an
-- ulp for about one value in five.
local function inverse(s, f)
  local v = s / f
  if v == 0 or v ~= v or v == math.huge or v == -math.huge then return v end
  local best, bd = v, digits(v)
  for _, k in ipairs { -2, -1, 1, 2 } do
    local c = bump(v, k)
    if c * f == s then
      local d = digits(c)
      if d < bd then best, bd = c, d end
    end
  end
  return best
end
M._inverse = inverse

-- A deep copy with each numeric field of the schema multiplied (dir = 1) or
-- divided (dir = -1, exactly inverting the multiplication) by its factor.
-- Anything else (strings, unknown keys, non-numbers) is copied untouched, for
-- hyd.params.validate to judge.
-- A set with axes (lua/hyd/axes.lua): each axis's sections too, by the top level's
-- constants (shared by every axis).
local function convert_set(p, dir)
  local out = require("hyd.params").copy(p)
  local params = require("hyd.params")
  local function convert(holder)
    for _, row in ipairs(schema()) do
      local v = params.get(holder, row[1], row[2])
      local f = type(v) == "number" and factor_of(row, p)
      if f and f ~= 1 then params.set(holder, row[1], row[2], dir > 0 and v * f or inverse(v, f)) end
    end
  end
  convert(out)
  if type(out.axes) == "table" then
    for _, axis in pairs(out.axes) do
      if type(axis) == "table" then convert(axis) end
    end
  end
  return out
end

function M.params_to_si(p)
  if type(p) ~= "table" then error("hyd.units.params_to_si: expected a parameter table, got " .. type(p), 2) end
  if p.units ~= nil and p.units ~= "in-lbf" then
    error("hyd.units.params_to_si: the set is already in " .. tostring(p.units), 2)
  end
  local out = convert_set(p, 1)
  out.units = "si"
  return out
end

function M.params_from_si(p)
  if type(p) ~= "table" then error("hyd.units.params_from_si: expected a parameter table, got " .. type(p), 2) end
  if p.units ~= "si" then
    error("hyd.units.params_from_si: expected a set with units = \"si\", got units = " .. tostring(p.units), 2)
  end
  local out = convert_set(p, -1)
  out.units = nil
  return out
end

-- A validation message about a converted SI set, with the field's SI value.
function M.si_message(msg, p)
  local s, k = msg:match("^([%w_]+)%.([%w_]+) = ")
  local v = s and type(p[s]) == "table" and p[s][k]
  local row = s and row_of(s, k)
  local extra = ""
  if type(v) == "number" and row then
    extra = string.format("; in SI: %s.%s = %s %s", s, k, core.fmt(v), row.si_unit)
  end
  return "units = \"si\" (checked in the core's inch-lbf units" .. extra .. "): " .. msg
end

-- Output columns' inch-lbf units, as hyd.units gave them before (every column of
-- hyd.columns; the table of columns, src/model/columns.c, owns them).
M.columns = core.units
setmetatable(M, { __index = core.units })

-- --- output columns --------------------------------------------------------------

local COLUMN = {}
for _, c in ipairs(core.column_table) do COLUMN[c.name] = c end

-- A column's unit in either system ("in-lbf" by default, or "si") and the factor
-- its stored value is shown with, from the C table.
function M.column_unit(name, system)
  local c = COLUMN[name]
  -- a run with axes: "<axis>.<column>" of a per-axis or total column
  local own = not c and type(name) == "string" and COLUMN[name:match("^[%a_][%w_]*%.(.+)$") or ""]
  if own and own.scope ~= "shared" then c = own end
  if not c then error(string.format("hyd.units.column_unit: unknown column %s (see hyd.columns)", tostring(name)), 2) end
  if system == nil or system == "in-lbf" then return c.unit, 1 end
  if system ~= "si" then error("hyd.units.column_unit: system must be \"si\" or \"in-lbf\", got " .. tostring(system), 2) end
  return c.si_unit, c.si_factor
end

return M
