-- schema_spec.lua: the parameter schema is one C table (src/model/schema.c). Every
-- key of it round-trips: set in Lua, built into a system, read back from the C
-- struct through the schema's offsets (sys:core_params()), and likewise through an
-- SI set; hyd.params, hyd.units and hyd.describe show that table and no other; and
-- docs/MODEL.md's parameter table agrees with it row by row.
local helpers = require("helpers")
local hyd = require "hyd"

local S = hyd.core.schema()
-- a field's value by section and key: a dotted key lives in a sub-table
local get, set = hyd.params.get, hyd.params.set

-- The preset that holds a field: tau only exists in the listing variant.
local function base_for(row)
  if row.key == "tau" then return hyd.presets.tm101644 { variant = "listing" } end
  local p = hyd.presets.tm101644()
  -- every end_stop choice valid: "compliant" needs a stiffness
  if row.key == "end_stop" then p.actuator.stop_stiffness = 1e5 end
  -- the relief by its gradient in place of its full-flow pressure (alternatives)
  if row.path == "relief.gradient" then p.relief.full_flow_pressure, p.relief.gradient = nil, 5 end
  -- a segmented line's fields exist when its sub-table is given (line_spec)
  local sub = row.key:match("^([^.]+)%.")
  if sub then p[row.section][sub] = { length = 240, diameter = 0.5, segments = 4 } end
  -- valve.lap in place of valve.deadband; valve.flow_curve (absent = linear)
  if row.path == "valve.lap" then p.valve.deadband, p.valve.lap = nil, { pa = 0.02, pb = 0.01, at = -0.01, bt = 0 } end
  if row.path == "valve.flow_curve" then p.valve.flow_curve = { { 0, 0 }, { 0.5, 0.25 }, { 1, 1 } } end
  -- order 2 needs its wn_hz and zeta (a cross rule)
  if row.path == "valve.order" then p.valve.wn_hz, p.valve.zeta = 60, 0.5 end
  -- a motor's fields are valid only on a rotary actuator (rotary_spec)
  if row.section == "motor" or row.path == "actuator.kind" then
    p.actuator.kind = "rotary"
    p.motor = { displacement = 1, inertia = 2, viscous = 1, coulomb = 20, stick_torque = 30,
      volume_a = 5, volume_b = 5, angle_min = -1, angle_max = 1, theta0 = 0.5 }
  end
  return p
end

-- A valid value of row other than the preset's: 0.1 % more, or a small positive
-- number for a zero (x0, leakage, laminar_dp); every cross-field rule still holds.
local function other_value(v, row)
  if type(v) == "table" then   -- valve.lap, valve.flow_curve: each number changed
    local c = {}
    for k, x in pairs(v) do c[k] = other_value(x) end
    if type(c[1]) == "table" then c[1][1], c[1][2] = 0, 0 end   -- a curve still starts at { 0, 0 }
    return c
  end
  if v == 0 then return 1e-3 end
  if row and row.rule == "angle" then return v * 0.999 end   -- 90 is the rule's bound
  if row and row.rule == "order" then return 3 - v end         -- 1 or 2
  if row and row.rule == "segments" then return v + 1 end      -- an integer
  return v * 1.001
end

-- Two readbacks agree except at path.
local function same_except(a, b, path)
  for _, row in ipairs(S.params) do
    if row.path ~= path and not (row.alt and path == row.section .. "." .. row.alt) then
      local x, y = get(a, row.section, row.key), get(b, row.section, row.key)
      if type(x) == "table" and type(y) == "table" then x, y = require("hyd.paramfile").literal(x), require("hyd.paramfile").literal(y) end
      if x ~= y then return row.path .. ": " .. tostring(x) .. " became " .. tostring(y) end
    end
  end
end

describe("hyd.core.schema()", function()
  it("is the table hyd.params, hyd.units and hyd.describe use", function()
    assert.are.equal(#S.params, #hyd.params.schema)
    local text = hyd.describe(hyd.presets.tm101644(), false)
    for i, row in ipairs(S.params) do
      local lua_row = hyd.params.schema[i]
      for _, k in ipairs { "section", "key", "unit", "si_unit", "listing", "meaning", "rule", "cfield" } do
        assert.are.equal(row[k], lua_row[k], row.path .. "." .. k)
      end
      assert.are.equal(row.unit, hyd.units.param_unit(row.section, row.key))
      assert.are.equal(row.si_unit, hyd.units.param_unit(row.section, row.key, "si"))
      assert.truthy(text:find(row.path, 1, true), row.path .. " not described")
    end
    assert.are.same(S.cross_rules, hyd.params.cross_rules)
  end)

  it("gives each field its own place in the C struct, alternatives sharing one", function()
    local at = {}
    for _, row in ipairs(S.params) do
      local other = at[row.offset]
      assert.is_true(other == nil or (row.alt ~= nil and other.key == row.alt),
        row.path .. " and " .. (other and other.path or "?") .. " share offset " .. row.offset)
      at[row.offset] = row
    end
  end)

  it("is a fresh table each call", function()
    local a = hyd.core.schema()
    a.params[1].unit = "furlong"
    assert.are_not.equal("furlong", hyd.core.schema().params[1].unit)
  end)
end)

describe("every schema key round-trips through Lua and C", function()
  it("reads back, from the C struct, each field set in Lua, and only that field", function()
    local n = 0
    for _, row in ipairs(S.params) do
      local p = base_for(row)
      local before = hyd.system(p):core_params()
      if row.path == "actuator.kind" then
        -- a linear actuator refuses a motor's fields, a rotary one needs them: each
        -- kind reads back from its own set (base_for's is the rotary one)
        local lin = hyd.presets.tm101644()
        lin.actuator.kind = nil                              -- absent: the first choice
        assert.are.equal("linear", hyd.system(lin):core_params().actuator.kind)
        lin.actuator.kind = "linear"
        assert.are.equal("linear", hyd.system(lin):core_params().actuator.kind)
        assert.are.equal("rotary", before.actuator.kind)
        n = n + 2
      elseif row.choices then
        for _, name in ipairs(row.choices) do
          p[row.section][row.key] = name
          local got = hyd.system(p):core_params()
          assert.are.equal(name, got[row.section][row.key], row.path)
          assert.is_nil(same_except(before, got, row.path))
          n = n + 1
        end
      else
        local v = other_value(get(p, row.section, row.key), row)
        set(p, row.section, row.key, v)
        local got = hyd.system(p):core_params()
        if row.key == "bandwidth_hz" then   -- stored as tau = 1/(2 pi f) and back
          assert.is.rel_near(v, got.valve.bandwidth_hz, 1e-15)
        elseif type(v) == "table" then
          assert.are.same(v, got[row.section][row.key], row.path)
        else
          assert.are.equal(v, get(got, row.section, row.key), row.path)
        end
        assert.is_nil(same_except(before, got, row.path))
        n = n + 1
      end
    end
    assert.is_true(n >= #S.params)
  end)

  it("builds the same C struct from an SI set as from its inch-lbf original", function()
    for _, variant in ipairs { "table1", "listing" } do
      local p = hyd.presets.tm101644 { variant = variant }
      local a = hyd.system(p):core_params()
      local b = hyd.system(hyd.units.params_to_si(p)):core_params()
      assert.are.same(a, b)
    end
  end)

  it("converts each field to SI with its schema factor", function()
    local p = hyd.presets.tm101644()
    local si = hyd.units.params_to_si(p)
    for _, row in ipairs(S.params) do
      local v = get(p, row.section, row.key)
      if type(v) == "number" then
        local f = row.si_factor
        if row.si_per then
          local s, k = row.si_per:match("^(.-)%.(.*)$")
          f = p[s][k] * f
        end
        assert.are.equal(v * f, get(si, row.section, row.key), row.path)
      end
    end
  end)

  it("names every field in the C validator's messages as the schema does", function()
    for _, row in ipairs(S.params) do
      if not row.choices then
        local p = base_for(row)
        set(p, row.section, row.key, 0 / 0)
        local ok, msg = hyd.params.validate(p)
        assert.is_nil(ok)
        assert.truthy(msg:find(row.path .. " = nan: expected " .. row.rule_text, 1, true), msg)
      end
    end
  end)
end)

describe("the cross-field rules", function()
  -- each rule broken once: the core alone (hyd.core.system, no Lua validation)
  -- refuses it with the message hyd.params.validate gives, naming the field
  local breaks = {
    { "valve.wn_hz", function(p) p.valve.order = 2 end },
    { "valve.zeta", function(p) p.valve.order, p.valve.wn_hz = 2, 60 end },
    { "actuator.rod_cap", function(p) p.actuator.rod_cap = 2 end },
    { "actuator.stop_stiffness", function(p) p.actuator.end_stop = "compliant" end },
    { "actuator.rod", function(p) p.actuator.rod = 2 end },
    { "actuator.stroke_min", function(p) p.actuator.stroke_min = 16.5 end },
    { "actuator.stroke_max", function(p) p.actuator.stroke_max = 17 end },
    { "actuator.x0", function(p) p.actuator.x0 = -0.5 end },
    { "actuator.weight_piston + actuator.weight_load", function(p)
      p.actuator.weight_piston, p.actuator.weight_load = 0, 0 end },
    { "actuator.coulomb", function(p) p.actuator.coulomb = 76 end },
    { "supply.return_pressure", function(p) p.supply.return_pressure = 3000 end },
    { "accumulator.precharge", function(p) p.accumulator.precharge = 3014.7 end },
    { "limits.p_min", function(p) p.limits.p_min = -20 end },
    { "constants.in3s_per_gpm", function(p) p.constants.in3s_per_gpm = 4 end },
    { "KACCM", function(p) p.accumulator.volume = 1e300 end },
    { "IPROD", function(p) p.actuator.weight_load = 1e5 end },
    { "valve.tau", function(p) p.valve.tau = 0.006 end },
    { "valve.tau", function(p) p.valve.bandwidth_hz = nil end },
  }
  it("are checked in C, with the same message as hyd.params.validate", function()
    for _, b in ipairs(breaks) do
      local p = hyd.presets.tm101644()
      b[2](p)
      local v, msg = hyd.params.validate(p)
      assert.is_nil(v, b[1])
      assert.truthy(msg:find(b[1], 1, true), msg)
      local ok, err = pcall(hyd.core.system, p)
      assert.is_false(ok, b[1])
      assert.are.equal("hyd.system: " .. msg, (tostring(err):gsub("^[^:]*:%d+: ", "")))
    end
    assert.are.equal(#S.cross_rules, 26)
  end)
end)

describe("sys:derived()", function()
  it("gives every quantity of the schema's derived table, and tau", function()
    local d = hyd.system(hyd.presets.tm101644()):derived()
    for _, q in ipairs(S.derived) do
      assert.is_number(d[q.name], q.name)
    end
    assert.is.rel_near(1 / (2 * math.pi * 25), d.tau, 1e-15)
    -- INITIAL's static balance, eq. (9) at rest: PCAP ACAP - PROD AROD = FSTAT
    assert.is.rel_near(d.fstat, d.ipcap * d.acap - d.iprod * d.arod, 1e-12)
  end)
end)

describe("docs/MODEL.md's parameter table", function()
  local text = helpers.read(helpers.path("docs/MODEL.md"))
  local sec = text:match("\n## 2%. Parameters\n(.-)\n## ")
  local rows = {}
  for line in sec:gmatch("[^\n]+") do
    local cells = {}
    for cell in line:gsub("\\|", "\1"):gmatch("|%s*([^|]-)%s*%f[|]") do cells[#cells + 1] = cell end
    local path = cells[1] and cells[1]:match("^`([%w_]+%.[%w_.]+)`$")
    if path then rows[#rows + 1] = { path = path, cells = cells } end
  end

  it("has one row per schema field, in the schema's order, with its C field, listing name and units", function()
    assert.are.equal(#S.params, #rows)
    for i, row in ipairs(S.params) do
      local doc = rows[i].cells
      assert.are.equal(row.path, rows[i].path)
      assert.are.equal(row.cfield, doc[2]:match("`([%w_.%[%]]+)`"), row.path)
      assert.are.equal(row.listing == "-" and "–" or row.listing, doc[3], row.path)
      assert.are.equal("`" .. row.unit .. "`", doc[4], row.path)
      assert.are.equal("`" .. row.si_unit .. "`", doc[5], row.path)
    end
  end)

  it("lists the derived quantities of section 3 by the schema's names", function()
    local s3 = text:match("\n## 3%. INITIAL.-\n(.-)\n## ")
    local names = {}
    for name in s3:gmatch("\n| `([%w_]+)` |") do names[#names + 1] = name end
    local want = {}
    for i, q in ipairs(S.derived) do want[i] = q.name end
    assert.are.same(want, names)
  end)
end)

describe("a set written before a component existed", function()
  it("is refused naming the section and how to fill it; hyd.merge with the preset builds", function()
    local old = hyd.presets.tm101644()
    old.pump, old.relief = nil, nil
    local ok, msg = pcall(hyd.system, old)
    assert.is_false(ok)
    assert.matches("missing parameter section pump", msg, 1, true)
    assert.matches("hyd.merge(hyd.presets.tm101644(), p)", msg, 1, true)
    local run = hyd.system(hyd.merge(hyd.presets.tm101644(), old)):simulate{ command = 0.1, t_end = 0.05 }
    assert.are.equal("ok", run.status)
  end)
end)
