-- hyd.params: the schema of a parameter set (every field of TM-101644's
-- listing, its unit, meaning and admissible range) and its validation.
-- hyd.system() validates with this before the C core ever sees the table.
local M = {}

-- One row per field: section, key, unit, listing name, meaning, rule.
-- Rules: "pos" (> 0), "nonneg" (>= 0), "frac" ([0, 1)), "any" (finite), "gt1" (> 1).
M.schema = {
  { "valve", "rated_flow", "gpm", "SERVFL", "servovalve flow at rated pressure drop", "pos" },
  { "valve", "rated_dp", "psid", "SERVPR", "servovalve pressure drop at rated flow", "pos" },
  { "valve", "deadband", "-", "DBAND", "spool overlap, fraction of full opening", "frac" },
  { "valve", "bandwidth_hz", "Hz", "f", "servovalve bandwidth; tau = 1/(2 pi f) (give this or tau)", "pos", optional = true },
  { "valve", "tau", "s", "TAU", "servovalve time constant (give this or bandwidth_hz)", "pos", optional = true },
  { "valve", "laminar_dp", "psid", "-", "laminar transition of the orifice law; 0 = pure square root", "nonneg" },
  { "accumulator", "volume", "gal", "VOLACC", "accumulator volume", "pos" },
  { "accumulator", "precharge", "psia", "PN2CHG", "initial nitrogen charge", "pos" },
  { "accumulator", "gamma", "-", "GAMM", "ratio of specific heats of the gas", "gt1" },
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

local META = { name = "string", variant = "string" }

local rules = {
  pos = { "a finite number > 0", function(v) return v > 0 end },
  nonneg = { "a finite number >= 0", function(v) return v >= 0 end },
  frac = { "a number in [0, 1)", function(v) return v >= 0 and v < 1 end },
  gt1 = { "a finite number > 1", function(v) return v > 1 end },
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

local function suggest(name, candidates)
  local best, bd = nil, math.huge
  for _, c in ipairs(candidates) do
    local d = distance(name, c)
    if d < bd then best, bd = c, d end
  end
  if best and bd <= math.max(2, #name // 3) then return "; did you mean " .. best .. "?" end
  return ""
end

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
  local a, v = p.actuator, p.valve
  if (v.tau == nil) == (v.bandwidth_hz == nil) then
    fail(string.format("valve.tau = %s, valve.bandwidth_hz = %s: expected exactly one of them",
      show(v.tau), show(v.bandwidth_hz)))
  end
  if a.rod >= a.bore then
    fail(string.format("actuator.rod = %s: expected less than actuator.bore = %s", show(a.rod), show(a.bore)))
  end
  if a.stroke_min >= a.stroke_max then
    fail(string.format("actuator.stroke_min = %s: expected less than actuator.stroke_max = %s",
      show(a.stroke_min), show(a.stroke_max)))
  end
  if a.stroke_max > a.length then
    fail(string.format("actuator.stroke_max = %s: expected at most actuator.length = %s",
      show(a.stroke_max), show(a.length)))
  end
  if a.weight_piston + a.weight_load <= 0 then
    fail(string.format("actuator.weight_piston + actuator.weight_load = %s: expected > 0",
      show(a.weight_piston + a.weight_load)))
  end
  local pabs = p.supply.pressure + p.constants.atm
  if p.accumulator.precharge >= pabs then
    fail(string.format("accumulator.precharge = %s psia: expected below the absolute system pressure %s psia",
      show(p.accumulator.precharge), show(pabs)))
  end
  if p.limits.p_min >= p.limits.p_max then
    fail(string.format("limits.p_min = %s: expected less than limits.p_max = %s",
      show(p.limits.p_min), show(p.limits.p_max)))
  end
  -- The INITIAL section's chamber pressures must lie inside the pressure limits.
  local acap = math.pi / 4 * a.bore ^ 2
  local arod = acap - math.pi / 4 * a.rod ^ 2
  local iprod = (p.supply.pressure * acap - (a.weight_piston + a.weight_load)) / (arod + acap)
  local ipcap = p.supply.pressure - iprod
  for name, pr in pairs { rod = iprod, cap = ipcap } do
    if pr < p.limits.p_min or pr > p.limits.p_max then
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
