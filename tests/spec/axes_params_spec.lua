-- axes_params_spec.lua: parameter sets with several axes on one supply (issue 15):
-- the two forms of `axes`, what is refused and how it is named, SI sets, parameter
-- files, hyd.merge, hyd.describe and study paths "axes.<axis>.<section>.<key>".
local hyd = require("hyd")
local helpers = require("helpers")
local axes = require("hyd.axes")

local P = hyd.presets.tm101644()

-- The paper's supply with the paper's axis under each name (map form).
local function two_axes()
  return hyd.merge(P, { axes = { aileron = {}, elevator = { actuator = { bore = 1.5, rod = 0.75 } } } })
end

local function msg_of(p)
  local ok, msg = hyd.params.validate(p)
  assert.is_nil(ok, "expected the set to be refused")
  return msg
end

describe("a parameter set with axes", function()
  it("keeps the shared sections at the top and the per-axis ones in each axis", function()
    local p = two_axes()
    for s in pairs(axes.per_axis) do assert.is_nil(p[s], s) end
    for _, s in ipairs(axes.shared_sections) do assert.same(P[s], p[s]) end
    assert.equal(1.5, p.axes.elevator.actuator.bore)
    assert.equal(P.actuator.bore, p.axes.aileron.actuator.bore)
    assert.equal(p, hyd.params.validate(p))
  end)

  it("expands to one complete single-axis set per axis, in name order (or the list's)", function()
    local names, sets = axes.expand(two_axes())
    assert.same({ "aileron", "elevator" }, names)
    for _, set in ipairs(sets) do
      assert.equal(set, hyd.params.validate(set))    -- each passes the single-axis checks
      assert.same(P.accumulator, set.accumulator)
    end
    assert.equal(1.5, sets[2].actuator.bore)
    local l = hyd.merge(P, { axes = { { name = "zulu" }, { name = "alpha" } } })
    assert.same({ "zulu", "alpha" }, (axes.expand(l)))
  end)

  it("leaves today's single-axis sets as they were", function()
    assert.is_false(axes.is_multi(P))
    assert.equal(P, hyd.params.validate(P))
    assert.same(hyd.presets.tm101644(), P)
  end)
end)

describe("a set with axes is refused by name", function()
  it("for a bad value, with the axis's path", function()
    local p = two_axes()
    p.axes.elevator.valve.deadband = 1.5
    assert.truthy(msg_of(p):find("axes.elevator.valve.deadband = 1.5: expected", 1, true))
    p = two_axes()
    p.axes.aileron.actuator.rod = 2.5
    assert.truthy(msg_of(p):find("axes.aileron.actuator.rod = 2.5: expected less than axes.aileron.actuator.bore", 1, true))
    p = two_axes()
    p.accumulator.volume = -1     -- shared: its plain path
    assert.truthy(msg_of(p):find("^accumulator.volume = %-1"))
  end)

  it("for an unknown or misspelt name, with a suggestion", function()
    local p = two_axes()
    p.axes.aileron.valve.bandwith_hz = 50
    assert.truthy(msg_of(p):find("unknown parameter axes.aileron.valve.bandwith_hz; did you mean "
      .. "axes.aileron.valve.bandwidth_hz?", 1, true))
    p = two_axes()
    p.axes.aileron.actuatr, p.axes.aileron.actuator = p.axes.aileron.actuator, nil
    assert.truthy(msg_of(p):find("unknown section axes.aileron.actuatr", 1, true))
    assert.truthy(msg_of(p):find("did you mean actuator?", 1, true))
  end)

  it("for a missing section, a shared section in an axis, a per-axis one at the top", function()
    local p = two_axes()
    p.axes.elevator.load = nil
    assert.truthy(msg_of(p):find("axes.elevator: missing section load", 1, true))
    p = two_axes()
    p.axes.elevator.accumulator = P.accumulator
    assert.truthy(msg_of(p):find("axes.elevator.accumulator: accumulator is shared by every axis", 1, true))
    p = two_axes()
    p.valve = P.valve
    assert.truthy(msg_of(p):find("valve: a per-axis section beside axes", 1, true))
    p = two_axes()
    p.axes.aileron.actuator.kind, p.axes.aileron.motor = "rotary", nil
    assert.truthy(msg_of(p):find("axes.aileron: missing section motor", 1, true))
  end)

  it("for two axes with the same name in the list form", function()
    local p = hyd.merge(P, { axes = { { name = "pitch" }, { name = "roll" } } })
    p.axes[3] = hyd.params.copy(p.axes[1])
    assert.truthy(msg_of(p):find('axes[3].name = "pitch": two axes with the same name (axes[1] has it too)', 1, true))
  end)

  it("for a bad axis name, no axis, both forms at once, too many axes", function()
    local p = two_axes()
    p.axes["left wing"] = p.axes.aileron
    assert.truthy(msg_of(p):find('axes key = "left wing": expected an axis name', 1, true))
    p = two_axes()
    p.axes = {}
    assert.truthy(msg_of(p):find("axes = {}: expected at least one axis", 1, true))
    p = two_axes()
    p.axes[1] = p.axes.aileron
    assert.truthy(msg_of(p):find("not both", 1, true))
    local many = {}
    for i = 1, axes.max_axes + 1 do many["a" .. i] = {} end
    p = hyd.merge(P, { axes = many })
    assert.truthy(msg_of(p):find(string.format("expected at most %d", axes.max_axes), 1, true))
  end)
end)

describe("an SI set with axes", function()
  it("converts every axis's fields and names the SI value of a bad one", function()
    local si = hyd.units.params_to_si(two_axes())
    assert.is.rel_near(1.5 * 0.0254, si.axes.elevator.actuator.bore, 1e-15)
    assert.is.rel_near(5 * 231 * 0.0254 ^ 3, si.accumulator.volume, 1e-12)
    local back = hyd.units.params_from_si(si)
    assert.equal(1.5, back.axes.elevator.actuator.bore)
    si.axes.elevator.actuator.rod = 0.1
    local err = helpers.raises("axes.elevator.actuator.rod", hyd.system, si)
    assert.truthy(err:find("in SI: axes.elevator.actuator.rod = 0.1 m", 1, true), err)
  end)
end)

describe("parameter files with axes", function()
  local tmp = helpers.tmpdir()

  it("save and load both forms back equal", function()
    for _, p in ipairs { two_axes(), hyd.merge(P, { axes = { { name = "zulu" }, { name = "alpha", load = { damping = 3 } } } }) } do
      local path = tmp .. "/axes_set.lua"
      assert.is_true(hyd.params.save(p, path))
      assert.same(p, assert(hyd.params.load(path)))
    end
  end)

  it("name the line of a bad per-axis field", function()
    local path = tmp .. "/axes_bad.lua"
    assert.is_true(hyd.params.save(hyd.merge(P, { axes = { { name = "zulu" }, { name = "alpha" } } }), path))
    local text = assert(io.open(path)):read("a")
    local lines, target = {}, nil
    for l in (text .. "\n"):gmatch("([^\n]*)\n") do lines[#lines + 1] = l end
    local seen = 0
    for i, l in ipairs(lines) do
      if l:find("^%s+bore = ") then
        seen = seen + 1
        if seen == 2 then target = i; lines[i] = l:gsub("bore = [%d.]+", "bore = -2.0") end
      end
    end
    local f = assert(io.open(path, "w")); f:write(table.concat(lines, "\n")); f:close()
    local ok, msg = hyd.params.load(path)
    assert.is_nil(ok)
    assert.truthy(msg:find(string.format(":%d: axes.alpha.actuator.bore = -2", target), 1, true), msg .. " (line " .. tostring(target) .. ")")
  end)
end)

describe("hyd.merge and hyd.describe with axes", function()
  it("merge takes a single-axis set as the template of new axes and merges axis by axis", function()
    local p = two_axes()
    local q = hyd.merge(p, { ["axes.elevator.valve.bandwidth_hz"] = 50,
      axes = { aileron = { valve = { deadband = 0 } }, rudder = {} } })
    assert.equal(50, q.axes.elevator.valve.bandwidth_hz)
    assert.equal(0, q.axes.aileron.valve.deadband)
    assert.equal(P.valve.deadband, p.axes.aileron.valve.deadband)   -- p untouched
    assert.is_nil(q.axes.rudder.valve)                               -- no template in a set with axes
    helpers.raises('unknown axis "ruder"', hyd.merge, p, { ["axes.ruder.valve.bandwidth_hz"] = 50 })
    helpers.raises("did you mean rudder", hyd.merge, q, { ["axes.ruder.valve.bandwidth_hz"] = 50 })
    helpers.raises("did you mean axes.aileron.valve.bandwidth_hz", hyd.merge, p,
      { axes = { aileron = { valve = { bandwith_hz = 50 } } } })
  end)

  it("describe lists the shared fields, then each axis's by path", function()
    local p = two_axes()
    local text = hyd.describe(p)
    local nshared, naxis = 0, 0
    for _, row in ipairs(hyd.params.schema) do
      if axes.per_axis[row.section] then naxis = naxis + 1 else nshared = nshared + 1 end
    end
    local lines = 0
    for _ in text:gmatch("\n") do lines = lines + 1 end
    assert.equal(2 + nshared + 2 * naxis, lines)
    assert.truthy(text:find("\n  axes.elevator.actuator.bore +1.5 ", 1))
    assert.truthy(text:find("\n  accumulator.volume +5.0 ", 1))
  end)
end)

describe("study paths into axes", function()
  local paths = require("hyd.paths")
  it("accept a per-axis field and refuse the rest by name", function()
    assert.equal("param", (paths.kind("axes.aileron.actuator.bore", "t")))
    local _, m = paths.kind("axes.aileron.accumulator.volume", "t")
    assert.truthy(m:find("accumulator is shared by every axis", 1, true), m)
    _, m = paths.kind("axes.aileron.actuator.broe", "t")
    assert.truthy(m:find("did you mean axes.aileron.actuator.bore", 1, true), m)
    local p = paths.params(two_axes(), { "axes.elevator.actuator.bore", "accumulator.volume" }, { 1.75, 2 })
    assert.equal(1.75, p.axes.elevator.actuator.bore)
    assert.equal(2, p.accumulator.volume)
    assert.equal(1.75, paths.get_param(p, "axes.elevator.actuator.bore"))
    helpers.raises('unknown axis "elevatr"', paths.params, p, { "axes.elevatr.actuator.bore" }, { 1 })
  end)
end)
