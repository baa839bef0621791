-- run_meta_spec.lua: run:write_csv(path, names, { meta = true }) writes
-- <name>.meta.lua beside the CSV (issue 18): the parameter set, the command's
-- expression, the solver options and statistics, the hydlua version and source
-- revision; hyd.meta.reproduce runs it again to the same rows.
local helpers = require("helpers")
local hyd = require("hyd")
local S = hyd.signal

local function same_rows(a, b)
  assert.are.same(a:columns(), b:columns())
  for _, c in ipairs(a:columns()) do assert.are.same(a:get(c), b:get(c), c) end
end

describe("run metadata", function()
  local dir = helpers.tmpdir()

  it("holds what the run was made from, and reproduces it row for row (SI set, BDF options)", function()
    local p = hyd.presets.tm101644 { units = "si" }
    p.valve.deadband = 0.015
    local sys = hyd.system(p)
    p.valve.deadband = 0.5   -- a later edit of the caller's table is not what the run used
    local cmd = 0.3 * S.step(0.01) + S.sine { amp = 0.01, freq_hz = 5 }
    local run = sys:simulate { command = cmd, t_end = 0.1, output_dt = 5e-4,
      solver = { method = "bdf", rtol = 1e-7 } }
    local csv = dir .. "/case2.csv"
    assert.is_true(run:write_csv(csv, nil, { meta = true }))
    local m = assert(hyd.meta.load(dir .. "/case2.meta.lua"))
    assert.are.equal(tostring(cmd), m.simulate.command)
    assert.are.equal(0.015, m.params.valve.deadband)
    assert.are.equal("si", m.params.units)
    assert.are.same({ method = "bdf", rtol = 1e-7 }, m.simulate.solver)
    assert.are.same(run.stats, m.stats)
    assert.are.equal("ok", m.status)
    assert.are.equal(hyd.version, m.hydlua.version)
    assert.are.equal(hyd.core.revision, m.hydlua.revision)
    assert.is_true(#m.hydlua.revision > 0)
    assert.are.equal("case2.csv", m.csv)
    assert.is_true(m.reproducible)
    -- the units are the schema's, as comments
    assert.truthy(helpers.read(dir .. "/case2.meta.lua"):find("bore = 0.0508,  -- [m], CYDIA", 1, true))
    same_rows(run, hyd.meta.reproduce(m))
  end)

  it("names the source revision git describes, when the tree is a checkout", function()
    local h = io.popen("git -C " .. helpers.path(".") .. " describe --always --dirty --tags 2>/dev/null")
    local rev = h:read("l")
    h:close()
    if rev and rev ~= "" then
      -- the build may predate the last edit of the tree: same commit, perhaps not "-dirty"
      assert.are.equal(rev:gsub("%-dirty$", ""), (hyd.core.revision:gsub("%-dirty$", "")))
    else
      assert.are.equal("unknown", hyd.core.revision)
    end
  end)

  it("reproduces a closed loop with the C PID", function()
    local sys = hyd.system(hyd.presets.tm101644())
    local run = sys:simulate { reference = 0.5 + 2 * S.step(0.01), t_end = 0.1,
      controller = hyd.controller.pid { kp = 2, ki = 0.5, rate_hz = 500 } }
    assert(run:write_csv(dir .. "/loop.csv", { "t", "x", "u" }, { meta = true }))
    local m = assert(hyd.meta.load(dir .. "/loop.meta.lua"))
    assert.are.same({ "t", "x", "u" }, m.columns)
    assert.are.equal(2, m.simulate.controller.pid.kp)
    same_rows(run, hyd.meta.reproduce(m))
  end)

  it("records a rotary actuator's load_torque and reproduces the run with it", function()
    local p = hyd.presets.tm101644()
    p.actuator.kind, p.supply.kind = "rotary", "ideal"
    p.motor = { displacement = 1.0, inertia = 2.0, viscous = 1.0, coulomb = 20.0, stick_torque = 30.0,
      volume_a = 5.0, volume_b = 5.0, angle_min = 0.0, angle_max = 0.0, theta0 = 0.0 }
    local torque = -500 * S.step(0.02)
    local run = hyd.system(p):simulate { command = 0.5, load_torque = torque, t_end = 0.05 }
    assert(run:write_csv(dir .. "/motor.csv", nil, { meta = true }))
    local m = assert(hyd.meta.load(dir .. "/motor.meta.lua"))
    assert.are.equal(tostring(torque), m.simulate.load_torque)
    local again = hyd.meta.reproduce(m)
    same_rows(run, again)
    -- the torque did act: without it the motor turns otherwise
    local free = hyd.system(p):simulate { command = 0.5, t_end = 0.05 }
    assert.is_true(math.abs(free:at(0.05, "omega") - again:at(0.05, "omega")) > 1e-6)
  end)

  it("says when a run cannot be reproduced (a Lua function command)", function()
    local sys = hyd.system(hyd.presets.tm101644())
    local run = sys:simulate { command = function(t) return t > 0.01 and 0.2 or 0 end, t_end = 0.02 }
    assert(run:write_csv(dir .. "/fn.csv", nil, { meta = true }))
    local m = assert(hyd.meta.load(dir .. "/fn.meta.lua"))
    assert.is_false(m.reproducible)
    assert.error_matches(function() hyd.meta.reproduce(m) end, "cannot hold", 1, true)
  end)

  it("is written only when asked, and its option is checked", function()
    local run = hyd.system(hyd.presets.tm101644()):simulate { command = 0.1, t_end = 0.01 }
    assert(run:write_csv(dir .. "/plain.csv"))
    assert.is_nil(io.open(dir .. "/plain.meta.lua"))
    assert.error_matches(function() run:write_csv(dir .. "/x.csv", nil, { metaa = true }) end,
      "did you mean meta?", 1, true)
  end)
end)
