-- study_loads_spec.lua: the loads of studies as sys:simulate takes them: load_force
-- for a cylinder, load_torque (lbf in, N m in SI) for a motor (actuator.kind =
-- "rotary"), the other refused by name; by axis name for a set with axes. Each row
-- equals sys:simulate with the same load, bit for bit; a study's digest tells two
-- loads apart; hyd.fit fits a loaded motor from its run (hyd.meta records the
-- torque). Before, a study took load_force only and gave it to a motor as a torque
-- with the force's SI factor, and refused load_torque as an unknown option.
local hyd = require("hyd")
local helpers = require("helpers")
local S = hyd.signal

local P = hyd.presets.tm101644()
local MOTOR = { displacement = 1.0, inertia = 2.0, viscous = 1.0, coulomb = 20.0, stick_torque = 30.0,
  volume_a = 5.0, volume_b = 5.0, angle_min = 0.0, angle_max = 0.0, theta0 = 0.0 }

local function motor(units)
  local p = hyd.merge(P, { actuator = { kind = "rotary" }, supply = { kind = "ideal" }, motor = MOTOR })
  if units == "si" then p = hyd.units.params_to_si(p) end
  return p
end

local TORQUE = -500 * S.step(0.02)

describe("a study's load", function()
  it("is a motor's load_torque, each row as sys:simulate gives it (in-lbf and SI)", function()
    for _, units in ipairs { "in-lbf", "si" } do
      local p = motor(units)
      local torque = units == "si" and TORQUE * (4.4482216152605 * 0.0254) or TORQUE
      local st = hyd.sweep{ params = p, vary = { ["motor.viscous"] = { p.motor.viscous, 2 * p.motor.viscous } },
        command = 0.5, load_torque = torque, t_end = 0.05, output_dt = 1e-3, workers = 2,
        outputs = { w = "final:omega", th = "max:theta" } }
      for _, r in ipairs(st.rows) do
        assert.equal("ok", r.status, r.message)
        local run = hyd.system(hyd.paths.params(p, { "motor.viscous" }, { r["motor.viscous"] })):simulate{ command = 0.5,
          load_torque = torque, t_end = 0.05, output_dt = 1e-3 }
        local w = run:get("omega")
        assert.equal(w[#w], r.w)
        assert.equal(run:max("theta"), r.th)
      end
      -- the torque acts
      local free = hyd.system(p):simulate{ command = 0.5, t_end = 0.05, output_dt = 1e-3 }
      local fw = free:get("omega")
      assert.is_true(math.abs(fw[#fw] - st.rows[1].w) > 1e-6 * math.abs(fw[#fw]))
    end
  end)

  it("refuses the other load by name", function()
    local function refused(frag, o)
      o.vary, o.t_end, o.command = o.vary or { ["valve.bandwidth_hz"] = { 20 } }, 0.01, 0.1
      helpers.raises(frag, hyd.sweep, o)
    end
    refused("hyd.sweep: load_force is for a linear actuator; actuator.kind = \"rotary\" takes load_torque",
      { params = motor(), load_force = 100 })
    refused("hyd.sweep: load_torque is for a rotary actuator (actuator.kind = \"rotary\"); a linear one "
      .. "takes load_force", { params = P, load_torque = 100 })
    -- rows of both kinds (a cylinder, then the motor: zipped) take neither
    local vary = { { "actuator.kind", { "linear", "rotary" } } }
    for k, v in pairs(MOTOR) do vary[#vary + 1] = { "motor." .. k, { 0, v } } end
    local o = { params = motor(), vary = vary, zip = true, command = 0.1, t_end = 0.01, outputs = { x = "max:x" } }
    for _, r in ipairs(hyd.sweep(o).rows) do assert.equal("ok", r.status, r.message) end
    o.load_torque = 10
    helpers.raises("hyd.sweep: load_torque: the rows mix linear and rotary actuators", hyd.sweep, o)
  end)

  it("goes to each axis by name in a set with axes, a rotary axis's as load_torque", function()
    local p = hyd.merge(P, { supply = { kind = "ideal" }, axes = { { name = "lin" },
      { name = "rot", actuator = { kind = "rotary" }, motor = MOTOR } } })
    local o = { command = { lin = 0.2, rot = 0.5 }, load_force = { lin = 200 }, load_torque = { rot = TORQUE },
      t_end = 0.05, output_dt = 1e-3 }
    local st = hyd.sweep{ params = p, vary = { ["axes.rot.motor.viscous"] = { 1, 2 } }, command = o.command,
      load_force = o.load_force, load_torque = o.load_torque, t_end = o.t_end, output_dt = o.output_dt,
      outputs = { th = "max:rot.theta", x = "max:lin.x" } }
    for _, r in ipairs(st.rows) do
      assert.equal("ok", r.status, r.message)
      local run = hyd.system(hyd.merge(p, { ["axes.rot.motor.viscous"] = r["axes.rot.motor.viscous"] })):simulate(o)
      assert.equal(run:max("rot.theta"), r.th)
      assert.equal(run:max("lin.x"), r.x)
    end
    helpers.raises("load_force.rot: axis rot is rotary", hyd.sweep, { params = p, vary = { ["axes.rot.motor.viscous"] = { 1 } },
      command = o.command, load_force = { rot = 1 }, t_end = 0.01 })
  end)

  it("is in the study's digest", function()
    local function digest(torque)
      return hyd.sweep{ params = motor(), vary = { ["motor.viscous"] = { 1 } }, command = 0.5, load_torque = torque,
        t_end = 0.01, outputs = { w = "max:omega" } }.digest
    end
    assert.equal(digest(-500), digest(-500))
    assert.are_not.equal(digest(-500), digest(-400))
  end)

  it("of a loaded motor's run comes with it as hyd.fit's data", function()
    local truth = motor()
    local data = hyd.system(truth):simulate{ command = 0.5, load_torque = TORQUE, t_end = 0.05, output_dt = 1e-3 }
    local start = hyd.merge(truth, { ["motor.viscous"] = 1.6 })
    local f = hyd.fit{ params = start, data = data, match = { omega = 1 }, progress = false,
      estimate = { ["motor.viscous"] = { 0.2, 5 } } }
    assert.equal("ok", f.status)
    assert.is.near(truth.motor.viscous, f.estimates["motor.viscous"], 1e-6 * truth.motor.viscous)
  end)
end)
