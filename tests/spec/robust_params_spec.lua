-- robust_params_spec.lua: hyd.system refuses every malformed parameter set, with a
-- message naming the field, the value and the rule, and never crashes.
--
-- The sets are generated from the presets: one field broken at a time for every
-- field of hyd.params.schema (wrong type, NaN, +-inf, out of range, missing), then
-- unknown keys, cross-field violations and seeded random combinations of several
-- broken fields. The count is printed (issue 7 asks for >= 200).
local helpers = require("helpers")
local hyd = require "hyd"

local schema = hyd.params.schema
local INF, NAN = math.huge, 0 / 0

-- A small seeded generator (xorshift64), so the combinations are the same on every
-- run and do not depend on math.random's state.
local rng = helpers.rng

-- The preset that holds a field: tau only exists in the listing variant.
local function base_for(section, key)
  if section == "valve" and key == "tau" then return hyd.presets.tm101644 { variant = "listing" } end
  local p = hyd.presets.tm101644()
  -- valve.lap in place of valve.deadband, and a flow curve
  if key == "lap" then p.valve.deadband, p.valve.lap = nil, { pa = 0.02, pb = 0.02, at = -0.01, bt = -0.01 } end
  if key == "flow_curve" then p.valve.flow_curve = { { 0, 0 }, { 0.5, 0.3 }, { 1, 1 } } end
  -- the relief by its gradient, in place of its full-flow pressure
  if section == "relief" and key == "gradient" then p.relief.full_flow_pressure, p.relief.gradient = nil, 5 end
  -- a segmented line's field (a dotted key) exists in its given sub-table
  local sub = key:match("^([^.]+)%.")
  if sub then p[section][sub] = { length = 240, diameter = 0.5, segments = 4 } end
  return p
end

-- How a value is shown in messages (hyd.params shows strings quoted).
local function shown(v)
  if type(v) == "string" then return string.format("%q", v) end
  if v ~= v then return "nan" end
  if type(v) == "table" then return "table" end
  return tostring(v)
end

-- Values outside each rule's range (finite numbers of the right type).
local OUT_OF_RANGE = {
  pos = { 0, -1, -1e-300 },
  nonneg = { -1, -1e-12 },
  frac = { 1, 1.5, -0.01 },
  gt1 = { 1, 0.5, -2 },
  gamma = { 1, 0.5, 2.5 },
  order = { 0, 3, 1.5, -1 },
  segments = { 0, 17, 1.5, -1 },
}
-- Fields whose range is a cross-field rule (or a tighter one than their row's).
local FIELD_OUT = {
  ["actuator.x0"] = { -0.5, 17.5 },                  -- outside the 17 in cylinder
  ["limits.p_min"] = { -20, -1e6, 6000 },            -- below vacuum; above p_max
  ["actuator.rod"] = { 2, 3 },                       -- not below bore = 2
  ["actuator.stroke_max"] = { 17, 20, 0.4 },         -- >= length; <= stroke_min
  ["actuator.stroke_min"] = { 16.5, 17 },            -- >= stroke_max
  ["actuator.coulomb"] = { 76, 1e6 },                -- above stick_force = 75
  ["actuator.stick_force"] = { 49 },                 -- below coulomb = 50
  ["supply.return_pressure"] = { 3000, 1e5 },        -- not below supply pressure
  ["accumulator.precharge"] = { 3014.7, 5000 },      -- not below the absolute supply pressure
  ["constants.in3s_per_gpm"] = { 4.0, 1 },           -- not in3_per_gal / 60
  ["limits.p_max"] = { 4 },                          -- below p_min = 5
}

local cases = {}   -- { name =, p =, fields = { paths the message may name }, value = shown or nil }
local function add(name, p, fields, value)
  cases[#cases + 1] = { name = name, p = p, fields = fields, value = value }
end

-- One field broken at a time.
for _, row in ipairs(schema) do
  local s, k, rule = row[1], row[2], row[6]
  local path = s .. "." .. k
  local function with(v)
    local p = base_for(s, k)
    hyd.params.set(p, s, k, v)
    return p
  end
  if rule == "enum" then
    for _, v in ipairs { "elastic", "", "LISTING", 1, true, {} } do
      add(path .. " = " .. shown(v), with(v), { path }, shown(v))
    end
  else
    for _, v in ipairs { "1", "0x10", true, {}, print } do
      add(path .. " wrong type " .. type(v), with(v), { path })
    end
    for _, v in ipairs { NAN, INF, -INF } do add(path .. " = " .. shown(v), with(v), { path }, shown(v)) end
    for _, v in ipairs(OUT_OF_RANGE[rule] or {}) do
      add(path .. " = " .. shown(v) .. " (" .. rule .. ")", with(v), { path }, shown(v))
    end
    for _, v in ipairs(FIELD_OUT[path] or {}) do
      add(path .. " = " .. shown(v) .. " (cross-field)", with(v), { path }, shown(v))
    end
    -- missing: for the optional pair tau/bandwidth_hz, dropping the one given leaves neither
    -- (valve.flow_curve alone may be absent: linear)
    if row.alt or not row.optional then add(path .. " missing", with(nil), { path }) end
  end
end

-- Unknown keys: a misspelt key in every section, a non-string key, unknown sections.
for _, s in ipairs(hyd.params.sections) do
  local p = hyd.presets.tm101644()
  local first
  for _, row in ipairs(schema) do
    if row[1] == s and not first then first = row[2] end
  end
  p[s][first .. "x"] = 1
  add("unknown key " .. s .. "." .. first .. "x", p, { s .. "." .. first .. "x" })
  p = hyd.presets.tm101644()
  p[s][1] = 5
  add("unknown key " .. s .. "[1]", p, { s .. ".1" })
  p = hyd.presets.tm101644()
  p[s] = nil
  add("missing section " .. s, p, { s })
  p = hyd.presets.tm101644()
  p[s] = 42
  add("section " .. s .. " not a table", p, { s }, "42")
end
do
  local p = hyd.presets.tm101644(); p.actuatr = p.actuator; p.actuator = nil
  add("misspelt section", p, { "actuatr" })
  p = hyd.presets.tm101644(); p.solver = { rtol = 1e-6 }
  add("unknown section", p, { "solver" })
  p = hyd.presets.tm101644(); p.name = 5
  add("name not a string", p, { "name" })
  p = hyd.presets.tm101644(); p.variant = {}
  add("variant not a string", p, { "variant" })
end

-- Cross-field rules and values the derived quantities overflow on.
do
  local function mk(name, fields, f)
    local p = hyd.presets.tm101644(); f(p); add(name, p, fields)
  end
  mk("tau and bandwidth_hz both", { "valve.tau" }, function(p) p.valve.tau = 0.006 end)
  mk("neither tau nor bandwidth_hz", { "valve.tau" }, function(p) p.valve.bandwidth_hz = nil end)
  mk("load too heavy for the supply", { "initial" }, function(p) p.actuator.weight_load = 1e5 end)
  mk("supply too high for p_max", { "initial" }, function(p) p.supply.pressure = 9000 end)
  mk("no moving mass", { "actuator.weight_piston" }, function(p)
    p.actuator.weight_piston, p.actuator.weight_load = 0, 0 end)
  mk("bore overflows the area", { "actuator.bore" }, function(p) p.actuator.bore = 1e200; p.actuator.rod = 1 end)
  mk("gas constant overflows", { "accumulator" }, function(p) p.accumulator.volume = 1e300 end)
  mk("g underflows the mass", { "constants.g" }, function(p) p.constants.g = 1e-320 end)
  mk("integer weights that would wrap", { "initial" }, function(p)
    p.actuator.weight_piston = math.maxinteger; p.actuator.weight_load = 2000 end)
  mk("stroke_min = stroke_max", { "actuator.stroke_min" }, function(p) p.actuator.stroke_min = 16.5 end)
end

-- Random combinations: 2 to 4 fields broken at once, from the single-field breaks.
local singles = {}
for _, row in ipairs(schema) do
  if row[6] ~= "enum" and not row.optional then singles[#singles + 1] = row end
end
local BAD = { "x", NAN, INF, -INF, -1, {}, false }
local rand = rng(0x5eed2024)
for i = 1, 120 do
  local p, fields, used = hyd.presets.tm101644(), {}, {}
  for _ = 1, 2 + math.floor(rand() * 3) do
    local row = singles[1 + math.floor(rand() * #singles)]
    local path = row[1] .. "." .. row[2]
    if not used[path] then
      used[path] = true
      fields[#fields + 1] = path
      local v = BAD[1 + math.floor(rand() * #BAD)]
      if rand() < 0.15 then v = nil end
      p[row[1]][row[2]] = v
    end
  end
  add("random combination " .. i .. ": " .. table.concat(fields, ", "), p, fields)
end

describe("hyd.system on malformed parameter sets", function()
  it("accepts both presets (the generators start from valid sets)", function()
    assert.is_truthy(hyd.system(hyd.presets.tm101644()))
    assert.is_truthy(hyd.system(hyd.presets.tm101644 { variant = "listing" }))
  end)

  it("refuses every one of at least 200 sets, naming the field, the value and the rule", function()
    assert.is_true(#cases >= 200, "only " .. #cases .. " malformed sets")
    local refused, problems = 0, {}
    for _, c in ipairs(cases) do
      local ok, err = pcall(hyd.system, c.p)
      local why
      if ok then
        why = "accepted"
      elseif type(err) ~= "string" or not err:find("hyd.system: ", 1, true) then
        why = "not a hyd.system message: " .. tostring(err)
      else
        local named = false
        for _, f in ipairs(c.fields) do
          if err:find(f, 1, true) then named = true end
        end
        if not named then why = "does not name " .. table.concat(c.fields, " or ") .. ": " .. err
        elseif not (err:find("expected", 1, true) or err:find("missing", 1, true)
                    or err:find("unknown", 1, true)) then
          why = "does not state the rule: " .. err
        elseif c.value and not err:find(c.value, 1, true) then
          why = "does not show the value " .. c.value .. ": " .. err
        end
        -- hyd.params.validate gives the same message without the prefix
        local v, msg = hyd.params.validate(c.p)
        if not why and (v ~= nil or "hyd.system: " .. msg ~= err) then
          why = "hyd.params.validate disagrees: " .. tostring(msg)
        end
      end
      if why then problems[#problems + 1] = c.name .. ": " .. why else refused = refused + 1 end
    end
    print(string.format("robust_params: %d malformed parameter sets tried, %d refused with a message naming the field",
      #cases, refused))
    assert.are.same({}, problems)
    assert.are.equal(#cases, refused)
  end)

  it("does not touch the caller's table when refusing it", function()
    local p = hyd.presets.tm101644()
    p.actuator.bore = NAN
    pcall(hyd.system, p)
    assert.is_true(p.actuator.bore ~= p.actuator.bore)
    assert.are.equal(1.375, p.actuator.rod)
  end)

  it("suggests the intended key for a misspelt one", function()
    local p = hyd.presets.tm101644()
    p.actuator.bor = 2; p.actuator.bore = nil
    local ok, err = pcall(hyd.system, p)
    assert.is_false(ok)
    assert.matches("did you mean actuator%.bore%?", err)
  end)
end)

-- The C core's own guard (hyd.core.system skips the Lua validation): every
-- numeric field non-finite, of the wrong type or outside its basic range is
-- refused there too, never turned into NaN outputs.
describe("hyd.core.system (the last guard in C)", function()
  it("refuses non-finite, wrongly typed and out-of-range numeric fields, naming them", function()
    local tried, problems = 0, {}
    for _, row in ipairs(schema) do
      local s, k, rule = row[1], row[2], row[6]
      if rule ~= "enum" then
        local path = s .. "." .. k
        local bads = { NAN, INF, -INF, "1" }
        for _, v in ipairs(OUT_OF_RANGE[rule] or {}) do bads[#bads + 1] = v end
        for _, v in ipairs(bads) do
          local p = base_for(s, k)
          hyd.params.set(p, s, k, v)
          tried = tried + 1
          local ok, err = pcall(hyd.core.system, p)
          -- a tau of the wrong type is read as "no tau", so bandwidth_hz is named
          local names = err and (tostring(err):find(path, 1, true)
            or (k == "tau" and tostring(err):find("valve.", 1, true)))
          if ok or not names then
            problems[#problems + 1] = path .. " = " .. shown(v) .. ": " .. (ok and "accepted" or err)
          end
        end
      end
    end
    print(string.format("robust_params: %d bad fields given to hyd.core.system, all refused", tried))
    assert.are.same({}, problems)
  end)

  it("refuses parameters whose derived quantities overflow", function()
    local p = hyd.presets.tm101644()
    p.accumulator.volume = 1e300
    local ok, err = pcall(hyd.core.system, p)
    assert.is_false(ok)
    assert.matches("KACCM", err)
    p = hyd.presets.tm101644()
    p.constants.g = 1e-320
    ok, err = pcall(hyd.core.system, p)
    assert.is_false(ok)
    assert.matches("moving mass", err)
  end)
end)
