-- rotary_spec.lua: a rotary actuator (actuator.kind = "rotary", the motor.*
-- fields): the linear model with both areas = the displacement D, the mass ->
-- the inertia J, x -> the angle theta, force -> torque, chamber volumes constant
-- and no gravity (docs/MODEL.md section 10). At steady speed the valve's flow
-- into port A, from the orifice law eq. (11) at the run's own steady pressures,
-- is D omega plus the cross-port leakage K (PA - PB), and the torque D (PA - PB)
-- balances the viscous, Coulomb and load torques.
require "helpers"
local hyd = require "hyd"

local LBF, IN = 4.4482216152605, 0.0254

local function motor(over)
  local p = hyd.presets.tm101644()
  p.actuator.kind = "rotary"
  p.supply.kind = "ideal"                  -- constant supply.pressure
  p.motor = { displacement = 1.0, inertia = 2.0, viscous = 1.0, coulomb = 20.0,
    stick_torque = 30.0, volume_a = 5.0, volume_b = 5.0, angle_min = 0.0, angle_max = 0.0,
    theta0 = 0.0 }
  p.actuator.leakage = 0.01
  for k, v in pairs(over or {}) do p.motor[k] = v end
  return p
end

local function last(r, c) local v = r:get(c); return v[#v] end

describe("a rotary actuator", function()
  it("runs at the speed the valve's flow gives: omega = (Q - QL)/D, Q from eq. (11)", function()
    local p = motor()
    local sys = hyd.system(p)
    local d = sys:derived()
    local TL = -500.0                                  -- against the motion (+ along +theta)
    local r = sys:simulate{ command = 0.5, load_torque = TL, t_end = 1.0 }
    assert.are.equal("ok", r.status)
    local D, K = p.motor.displacement, p.actuator.leakage
    local w, pa, pb = last(r, "omega"), last(r, "pcap"), last(r, "prod")
    assert.truthy(w > 10, "the motor spins up")
    -- steady: the spool at the command, flows from the motion (eqs. 6, 19, 20)
    local y = 0.5 - p.valve.deadband
    local q = D * w
    local psrvp = p.supply.pressure - p.piping.k_supply * q * q
    local psrvb = pa + p.piping.k_cap * q * q
    local Q = y * d.kqser * math.sqrt(psrvp - psrvb)
    local QL = K * (pa - pb)
    assert.truthy(QL > 0)
    assert.truthy(math.abs(w - Q / D) <= QL / D * (1 + 1e-6), "within the leakage's share")
    assert.near(w, (Q - QL) / D, 1e-6 * w)
    -- the same on the return side (eqs. 12, 21, 22): port B passes D omega + QL too
    local psrva = pb - p.piping.k_rod * q * q
    local psrvt = p.supply.return_pressure + p.piping.k_return * q * q
    assert.near(w, (y * d.kqser * math.sqrt(psrva - psrvt) - QL) / D, 1e-6 * w)
    -- torques: D (PA - PB) + TL = c omega + T_coulomb
    assert.near(last(r, "torque"), D * (pa - pb), 1e-9 * math.abs(D * (pa - pb)))
    assert.near(D * (pa - pb) + TL, p.motor.viscous * w + p.motor.coulomb, 1e-6 * 500)
    -- columns as a user expects them
    assert.near(last(r, "rpm"), w * 60 / (2 * math.pi), 1e-9 * w)
    assert.near(last(r, "theta"), last(r, "x"), 0)
    assert.are.equal("rad/s", r:unit("omega"))
    assert.are.equal("lbf in", r:unit("torque"))
    -- no leakage: exactly Q/D
    local p0 = motor(); p0.actuator.leakage = 0
    local r0 = hyd.system(p0):simulate{ command = 0.5, load_torque = TL, t_end = 1.0 }
    local w0, pa0 = last(r0, "omega"), last(r0, "pcap")
    local q0 = D * w0
    local Q0 = y * d.kqser * math.sqrt(p.supply.pressure - (p.piping.k_supply + p.piping.k_cap) * q0 * q0 - pa0)
    assert.near(w0, Q0 / D, 1e-6 * w0)
  end)

  it("starts at rest with the chambers balancing the load torque (no gravity)", function()
    -- no leakage: a closed valve then holds the load (with it, the load turns the
    -- shaft back through the leak)
    local p = motor(); p.actuator.leakage = 0
    local r = hyd.system(p):simulate{ command = 0.0, load_torque = -300, t_end = 0.05 }
    local pa, pb = r:get("pcap")[1], r:get("prod")[1]
    assert.near(p.motor.displacement * (pa - pb), 300, 1e-9 * 300)
    assert.near(pa + pb, p.supply.pressure, 1e-9 * p.supply.pressure)
    assert.near(0, last(r, "omega"), 1e-12)              -- stuck: 0 net torque
  end)

  it("stops at its angle limits when it has them, and turns freely without", function()
    local r = hyd.system(motor{ angle_min = -1, angle_max = 3 }):simulate{ command = 0.5, t_end = 0.5 }
    assert.near(3, r:max("theta"), 1e-12)
    local free = hyd.system(motor()):simulate{ command = 0.5, t_end = 0.5 }
    assert.truthy(free:max("theta") > 10)                 -- rad: several turns
  end)

  it("converts to SI at the edge: the same run in rad, rad/s and N m", function()
    local p = motor()
    local r = hyd.system(p):simulate{ command = 0.5, load_torque = -500, t_end = 0.3 }
    local rs = hyd.system(hyd.units.params_to_si(p)):simulate{ command = 0.5,
      load_torque = -500 * LBF * IN, t_end = 0.3 }
    assert.are.equal("N m", rs:unit("torque"))
    assert.are.equal("rad", rs:unit("theta"))
    assert.near(last(r, "omega"), last(rs, "omega"), 1e-7 * last(r, "omega"))
    assert.near(last(r, "torque") * LBF * IN, last(rs, "torque"), 1e-7 * math.abs(last(rs, "torque")))
    assert.near(last(r, "rpm"), last(rs, "rpm"), 1e-7 * last(r, "rpm"))
  end)

  it("has its columns only in rotary runs", function()
    local lin = hyd.system(hyd.presets.tm101644()):simulate{ command = 0.1, t_end = 0.01 }
    for _, c in ipairs(lin:columns()) do
      assert.are_not.equal("omega", c)
    end
    assert.error_matches(function() lin:get("omega") end, "only in rotary runs")
  end)
end)

describe("rotary input refused by name", function()
  local function refused(p, pat)
    assert.error_matches(function() hyd.system(p) end, pat)
  end
  it("an unknown kind", function()
    local p = hyd.presets.tm101644(); p.actuator.kind = "turbine"
    refused(p, "actuator.kind")
  end)
  it("a negative or missing displacement, inertia or volume", function()
    refused(motor{ displacement = -1 }, "motor.displacement")
    refused(motor{ displacement = 0 }, "motor.displacement = 0: expected > 0")
    refused(motor{ inertia = 0 }, "motor.inertia")
    refused(motor{ volume_b = 0 }, "motor.volume_b")
    refused(motor{ coulomb = 40 }, "motor.coulomb = 40: expected at most motor.stick_torque")
    refused(motor{ angle_min = 2, angle_max = 1 }, "motor.angle_min = 2")
  end)
  it("a motor field on a linear actuator, a linear-only one on a motor", function()
    local p = hyd.presets.tm101644(); p.motor.inertia = 2
    refused(p, "motor.inertia = 2: expected 0 with actuator.kind = \"linear\"")
    p = motor(); p.actuator.rod_cap = 0.5
    refused(p, "actuator.rod_cap = 0.5: expected 0 with actuator.kind = \"rotary\"")
    p = motor(); p.load.spring_rate = 10
    refused(p, "load.spring_rate")
    p = motor(); p.actuator.end_stop = "compliant"; p.actuator.stop_stiffness = 1e5
    refused(p, "actuator.end_stop")
  end)
  it("load_force on a motor, load_torque on a cylinder, a load_torque of the wrong type", function()
    local rot = hyd.system(motor())
    assert.error_matches(function() rot:simulate{ command = 0.1, load_force = 10 } end,
      "load_force .* takes load_torque")
    local lin = hyd.system(hyd.presets.tm101644())
    assert.error_matches(function() lin:simulate{ command = 0.1, load_torque = 10 } end,
      "load_torque .* takes load_force")
    assert.error_matches(function() rot:simulate{ command = 0.1, load_torque = "x" } end,
      "load_torque")
  end)
end)
