-- hyd.params: the schema of a parameter set (every field of TM-101644's
-- listing, its unit, meaning and admissible range) and its validation.
-- hyd.system() validates with this before the C core ever sees the table.
local M = {}

-- One row per field: section, key, unit, listing name, meaning, rule.
-- Rules: "pos" (> 0), "nonneg" (>= 0), "frac" ([0, 1)), "any" (finite), "gt1" (> 1),
-- "gamma" ((1, 2]). Cross-field rules follow the table in check().
M.schema = {
  { "valve", "rated_flow", "gpm", "SERVFL", "servovalve flow at rated pressure drop", "pos" },
  { "valve", "rated_dp", "psid", "SERVPR", "servovalve pressure drop at rated flow", "pos" },
  { "valve", "deadband", "-", "DBAND", "spool overlap, fraction of full opening", "frac" },
  { "valve", "bandwidth_hz", "Hz", "f", "servovalve bandwidth; tau = 1/(2 pi f) (give this or tau)", "pos", optional = true },
  { "valve", "tau", "s", "TAU", "servovalve time constant (give this or bandwidth_hz)", "pos", optional = true },
  { "valve", "laminar_dp", "psid", "-", "laminar transition of the orifice law; 0 = pure square root", "nonneg" },
  { "accumulator", "volume", "gal", "VOLACC", "accumulator volume", "pos" },
  { "accumulator", "precharge", "psia", "PN2CHG", "initial nitrogen charge", "pos" },
  { "accumulator", "gamma", "-", "GAMM", "ratio of specific heats of the gas", "gamma" },
  { "piping", "k_supply", "lbf s^2/in^8", "KQSUP", "supply line loss, DP = K Q|Q|", "nonneg" },
  { "piping", "k_return", "lbf s^2/in^8", "KQRET", "return line loss", "nonneg" },
  { "piping", "k_cap", "lbf s^2/in^8", "KQCAP", "cap line loss", "nonneg" },
  { "piping", "k_rod", "lbf s^2/in^8", "KQROD", "rod line loss", "nonneg" },
  { "supply", "pressure", "psig", "POILCG", "initial system (supply) pressure", "pos" },
  { "supply", "return_pressure", "psig", "PRET", "return pressure", "nonneg" },
  { "fluid", "bulk_modulus", "psi", "B", "fluid bulk modulus", "pos" },
  { "actuator", "length", "in", "CYSTK", "cylinder length", "pos" },
  { "actuator", "bore", "in", "CYDIA", "piston diameter", "pos" },
  { "actuator", "rod", "in", "RODDIA", "rod diameter", "nonneg" },
  { "actuator", "weight_piston", "lbf", "WACTR", "piston and rod weight", "nonneg" },
  { "actuator", "weight_load", "lbf", "WLOAD", "load weight", "nonneg" },
  { "actuator", "viscous", "lbf s/in", "KFV", "viscous damping", "nonneg" },
  { "actuator", "stick_force", "lbf", "FSTK", "sticking (breakaway) force", "nonneg" },
  { "actuator", "coulomb", "lbf", "FCOL", "Coulomb friction force", "nonneg" },
  { "actuator", "leakage", "in^5/(lbf s)", "KQACT", "piston seal leakage, QL = K (PCAP - PROD)", "nonneg" },
  { "actuator", "stroke_min", "in", "ALL", "lower limit of the X integrator", "pos" },
  { "actuator", "stroke_max", "in", "AUL", "upper limit of the X integrator", "pos" },
  { "actuator", "x0", "in", "IX", "initial position (clamped to the stroke limits)", "any" },
  { "actuator", "end_stop", "-", "-", "\"listing\" (x held, XDOT integrates) or \"inelastic\" (velocity zeroed)", "stop" },
  { "limits", "p_min", "psig", "LL", "lower limit of the pressure integrators", "any" },
  { "limits", "p_max", "psig", "UL", "upper limit of the pressure integrators", "pos" },
  { "constants", "atm", "psia", "ATM", "local atmospheric pressure", "pos" },
  { "constants", "g", "in/s^2", "ACCG", "gravitational acceleration", "pos" },
  { "constants", "in3_per_gal", "in^3/gal", "INPGAL", "cubic inches per gallon", "pos" },
  { "constants", "in3s_per_gpm", "(in^3/s)/gpm", "CNVRT", "in^3/s per gal/min", "pos" },
}

-- The cross-field rules check() applies after every field passed its own rule, in
-- words (for docs and messages; the code below is the definition).
M.cross_rules = {
  "exactly one of valve.tau and valve.bandwidth_hz",
  "actuator.rod < actuator.bore",
  "actuator.stroke_min < actuator.stroke_max < actuator.length",
  "0 <= actuator.x0 <= actuator.length",
  "actuator.weight_piston + actuator.weight_load > 0",
  "actuator.coulomb <= actuator.stick_force",
  "supply.return_pressure < supply.pressure",
  "accumulator.precharge < supply.pressure + constants.atm (absolute)",
  "limits.p_min >= -constants.atm (no pressure below vacuum)",
  "limits.p_min < limits.p_max",
  "constants.in3s_per_gpm = constants.in3_per_gal / 60 (within 1 %)",
  "the derived areas, mass, valve coefficient, gas volume and P V^gamma finite and > 0",
  "the initial chamber pressures (INITIAL's IPROD, IPCAP) within [limits.p_min, limits.p_max]",
}

local META = { name = "string", variant = "string" }

local rules = {
  pos = { "a finite number > 0", function(v) return v > 0 end },
  nonneg = { "a finite number >= 0", function(v) return v >= 0 end },
  frac = { "a number in [0, 1)", function(v) return v >= 0 and v < 1 end },
  gt1 = { "a finite number > 1", function(v) return v > 1 end },
  -- 1.4 for nitrogen; 5/3 (monatomic ideal gas) is the physical ceiling, 2 leaves room
  -- for real-gas fits while keeping VLN20^GAMM (eq. 14) far from overflow.
  gamma = { "a number in (1, 2]", function(v) return v > 1 and v <= 2 end },
  any = { "a finite number", function() return true end },
}

local function show(v)
  if type(v) == "string" then return string.format("%q", v) end
  if v ~= v then return "nan" end
  return tostring(v)
end

-- Levenshtein distance, for "did you mean" on a misspelt key.
local function distance(a, b)
  local prev, cur = {}, {}
  for j = 0, #b do prev[j] = j end
  for i = 1, #a do
    cur[0] = i
    for j = 1, #b do
      local cost = a:byte(i) == b:byte(j) and 0 or 1
      cur[j] = math.min(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost)
    end
    prev, cur = cur, prev
  end
  return prev[#b]
end

-- "; did you mean X?" for the candidate nearest to name, or "" when none is near.
local function suggest(name, candidates)
  local best, bd = nil, math.huge
  for _, c in ipairs(candidates) do
    local d = distance(name, c)
    if d < bd then best, bd = c, d end
  end
  if best and bd <= math.max(2, #name // 3) then return "; did you mean " .. best .. "?" end
  return ""
end

M.suggest = suggest

-- Problems travel as an error object that validate() turns into nil, message.
local Problem = {}
local function fail(msg) error(setmetatable({ msg = msg }, Problem), 0) end

-- The fields of the schema, by section.
local sections, order = {}, {}
for _, row in ipairs(M.schema) do
  local s = row[1]
  if not sections[s] then sections[s] = {}; order[#order + 1] = s end
  sections[s][row[2]] = row
end
M.sections = order

local function all_paths()
  local t = {}
  for _, row in ipairs(M.schema) do t[#t + 1] = row[1] .. "." .. row[2] end
  return t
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

function check(p)
  if type(p) ~= "table" then fail("parameters must be a table, got " .. type(p)) end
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
    if sec == nil then fail("missing parameter section " .. s) end
    for k in pairs(sec) do
      if not sections[s][k] then
        fail("unknown parameter " .. s .. "." .. tostring(k) .. suggest(s .. "." .. tostring(k), all_paths()))
      end
    end
  end
  for _, row in ipairs(M.schema) do
    local s, k, rule = row[1], row[2], row[6]
    local v, path = p[s][k], s .. "." .. k
    if v == nil then
      if not row.optional and rule ~= "stop" then fail("missing parameter " .. path .. " (" .. row[5] .. ", " .. row[3] .. ")") end
    elseif rule == "stop" then
      if v ~= "listing" and v ~= "inelastic" then
        fail(string.format("%s = %s: expected \"listing\" or \"inelastic\"", path, show(v)))
      end
    elseif type(v) ~= "number" or v ~= v or v == math.huge or v == -math.huge
        or not rules[rule][2](v) then
      fail(string.format("%s = %s: expected %s (%s)", path, show(v), rules[rule][1], row[3]))
    end
  end
  local v = p.valve
  -- Cross-field rules on float copies: integer fields must not wrap (maxinteger + 1).
  local f = {}
  for _, row in ipairs(M.schema) do
    local x = p[row[1]][row[2]]
    f[row[1]] = f[row[1]] or {}
    if type(x) == "number" then f[row[1]][row[2]] = x + 0.0 end
  end
  local a, c = f.actuator, f.constants
  if (v.tau == nil) == (v.bandwidth_hz == nil) then
    fail(string.format("valve.tau = %s, valve.bandwidth_hz = %s: expected exactly one of them",
      show(v.tau), show(v.bandwidth_hz)))
  end
  local function below(name, x, what, y, rel)
    fail(string.format("%s = %s: expected %s %s = %s", name, show(x), rel or "less than", what, show(y)))
  end
  if a.rod >= a.bore then below("actuator.rod", a.rod, "actuator.bore", a.bore) end
  if a.stroke_min >= a.stroke_max then
    below("actuator.stroke_min", a.stroke_min, "actuator.stroke_max", a.stroke_max)
  end
  -- Strictly: at x = length the rod chamber has no volume and eq. (8) divides by it.
  if a.stroke_max >= a.length then below("actuator.stroke_max", a.stroke_max, "actuator.length", a.length) end
  if a.x0 < 0 or a.x0 > a.length then
    fail(string.format("actuator.x0 = %s: expected a position in the cylinder, [0, actuator.length = %s]",
      show(a.x0), show(a.length)))
  end
  if a.weight_piston + a.weight_load <= 0 then
    fail(string.format("actuator.weight_piston + actuator.weight_load = %s: expected > 0",
      show(a.weight_piston + a.weight_load)))
  end
  -- Kinetic friction above the breakaway force would push the piston against the
  -- net force that freed it (and chatter at every velocity reversal).
  if a.coulomb > a.stick_force then
    below("actuator.coulomb", a.coulomb, "actuator.stick_force", a.stick_force, "at most")
  end
  if f.supply.return_pressure >= f.supply.pressure then
    below("supply.return_pressure", f.supply.return_pressure, "supply.pressure", f.supply.pressure)
  end
  local pabs = f.supply.pressure + c.atm
  if f.accumulator.precharge >= pabs then
    fail(string.format("accumulator.precharge = %s psia: expected below the absolute system pressure %s psia",
      show(p.accumulator.precharge), show(pabs)))
  end
  if f.limits.p_min < -c.atm then
    fail(string.format("limits.p_min = %s: expected at least -constants.atm = %s (absolute vacuum)",
      show(f.limits.p_min), show(-c.atm)))
  end
  if f.limits.p_min >= f.limits.p_max then
    below("limits.p_min", f.limits.p_min, "limits.p_max", f.limits.p_max)
  end
  -- CNVRT converts gal/min to in^3/s: it is INPGAL / 60 (3.85 = 231 / 60).
  if math.abs(c.in3s_per_gpm - c.in3_per_gal / 60) > 1e-2 * (c.in3_per_gal / 60) then
    fail(string.format("constants.in3s_per_gpm = %s: expected constants.in3_per_gal / 60 = %s (within 1 %%)",
      show(c.in3s_per_gpm), show(c.in3_per_gal / 60)))
  end
  -- What INITIAL derives must be finite: fields far beyond physics overflow.
  local acap = math.pi / 4 * a.bore ^ 2
  local arod = acap - math.pi / 4 * a.rod ^ 2
  local vln20 = f.accumulator.volume * c.in3_per_gal * f.accumulator.precharge / pabs
  local derived = {
    { "piston area (actuator.bore)", acap },
    { "rod-side area (actuator.bore, actuator.rod)", arod },
    { "moving mass (actuator.weight_piston + actuator.weight_load) / constants.g",
      (a.weight_piston + a.weight_load) / c.g },
    { "valve coefficient (valve.rated_flow, valve.rated_dp, eq. 13)",
      c.in3s_per_gpm * f.valve.rated_flow / math.sqrt(f.valve.rated_dp) },
    { "initial gas volume (accumulator.volume, accumulator.precharge, eq. 14)", vln20 },
    { "accumulator constant P V^gamma (accumulator.*, eq. 14)", pabs * vln20 ^ f.accumulator.gamma },
  }
  for _, d in ipairs(derived) do
    if not (d[2] > 0 and d[2] < math.huge) then
      fail(string.format("derived %s = %s: expected a finite number > 0", d[1], show(d[2])))
    end
  end
  -- The INITIAL section's chamber pressures must lie inside the pressure limits.
  local iprod = (f.supply.pressure * acap - (a.weight_piston + a.weight_load)) / (arod + acap)
  local ipcap = f.supply.pressure - iprod
  for _, x in ipairs { { "rod", iprod }, { "cap", ipcap } } do
    local name, pr = x[1], x[2]
    if not (pr >= f.limits.p_min and pr <= f.limits.p_max) then
      fail(string.format("initial %s pressure %.6g psig (from supply.pressure and the weights): expected within limits [%s, %s]",
        name, pr, show(p.limits.p_min), show(p.limits.p_max)))
    end
  end
  return p
end

-- A deep copy, so a system never shares its table with the caller's edits.
function M.copy(t)
  if type(t) ~= "table" then return t end
  local c = {}
  for k, v in pairs(t) do c[k] = M.copy(v) end
  return c
end

return M
