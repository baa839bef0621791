-- end_stop_spec.lua: the compliant end stop (actuator.end_stop = "compliant";
-- src/model/stop.c). Below ALL the piston meets a spring K and damper C:
--   F = K (ALL - x) - C xdot   while in contact (events at x = ALL in and out).
-- A horizontal piston (no weight along the rod) without friction, in oil made so
-- soft (bulk modulus 1e-3 psi) that the chambers' stiffness B A^2/V, ~0.006
-- lbf/in, is 1e-7 of K and their force a few 1e-3 lbf, is pushed toward the stop
-- by a short load_force and
-- coasts into it. Then the contact is the linear oscillator M xddot = -K d - C
-- ddot (d = ALL - x): with zeta = C / (2 sqrt(K M)) and wd = wn sqrt(1 - zeta^2),
--   contact lasts pi / wd, the rebound speed is e v_in, e = exp(-zeta pi / sqrt(1
--   - zeta^2)), undamped the deepest penetration is v_in / wn, and the kinetic
-- energy lost, M (v_in^2 - v_out^2) / 2, is the damper's work -int F xdot dt
-- (the spring gives back what it stored).
require "helpers"
local hyd = require "hyd"
local S = hyd.signal

local K = 1e5            -- lbf/in

local function system(zeta, x0)
  local p = hyd.presets.tm101644()
  local a = p.actuator
  local m = (a.weight_piston + a.weight_load) / p.constants.g
  a.angle_deg, a.viscous, a.coulomb, a.stick_force = 0, 0, 0, 0
  a.x0 = x0 or 2
  a.end_stop, a.stop_stiffness = "compliant", K
  a.stop_damping = 2 * zeta * math.sqrt(K * m)
  p.fluid.bulk_modulus = 1e-3
  return hyd.system(p), m, p
end

-- pushed toward ALL with 2000 lbf for 20 ms from t = 0.01 s, then coasting
local PUSH = -2000 * (S.step(0.01) - S.step(0.03))

local function impact(zeta, side)
  side = side or -1                -- -1: into ALL from x = 2; +1: into AUL from x = 15
  local sys, m, p = system(zeta, side < 0 and 2 or 15)
  local run = sys:simulate{ command = 0, load_force = -side * PUSH, t_end = 0.3, output_dt = 1e-5,
    solver = { rtol = 1e-9 } }
  assert.are.equal("ok", run.status)
  local t, x, v, f = run:get("t"), run:get("x"), run:get("xdot"), run:get("fstop")
  local first, last
  for i = 1, #t do
    if f[i] ~= 0 then first = first or i; last = i end
  end
  assert.truthy(first, "no contact")
  local work, dmax = 0, 0
  for i = first - 1, last do       -- trapezoid over the contact (f = 0 outside)
    work = work + 0.5 * (f[i] * v[i] + f[i + 1] * v[i + 1]) * (t[i + 1] - t[i])
  end
  for i = first, last do
    dmax = math.max(dmax, side < 0 and p.actuator.stroke_min - x[i] or x[i] - p.actuator.stroke_max)
  end
  return { v_in = side * v[first - 1], v_out = -side * v[last + 1], work = work, dmax = dmax, m = m,
    duration = t[last] - t[first], run = run }
end

describe("the compliant end stop", function()
  it("is elastic without damping: the piston leaves as fast as it came, d_max = v_in / wn", function()
    local r = impact(0)
    local wn = math.sqrt(K / r.m)
    print(string.format("\n  K = %g lbf/in, C = 0: v_in %.6f in/s, v_out %.6f in/s; d_max %.6f in vs v_in/wn %.6f;"
      .. " contact %.5f s vs pi/wn %.5f", K, r.v_in, r.v_out, r.dmax, r.v_in / wn, r.duration, math.pi / wn))
    assert.is_true(r.v_in > 5)
    assert.is.rel_near(r.v_in, r.v_out, 1e-6)
    assert.is.rel_near(r.v_in / wn, r.dmax, 1e-4)
    assert.is.near(math.pi / wn, r.duration, 2e-5)          -- two samples
    assert.is.near(0, r.work, 1e-3 * 0.5 * r.m * r.v_in ^ 2)
  end)

  it("is the same spring at the upper stop (AUL)", function()
    local lo, hi = impact(0, -1), impact(0, 1)
    assert.is.rel_near(lo.v_in, hi.v_in, 1e-4)     -- the chambers differ a little on the way
    assert.is.rel_near(lo.dmax, hi.dmax, 1e-4)
    assert.is.rel_near(hi.v_in, hi.v_out, 1e-6)
  end)

  for _, zeta in ipairs { 0.1, 0.3 } do
    it(("balances the energy on impact with damping (zeta = %g)"):format(zeta), function()
      local r = impact(zeta)
      local e = math.exp(-zeta * math.pi / math.sqrt(1 - zeta ^ 2))
      local lost = 0.5 * r.m * (r.v_in ^ 2 - r.v_out ^ 2)
      print(string.format("\n  zeta %.2f: restitution %.6f vs exp(-zeta pi/sqrt(1-zeta^2)) %.6f; kinetic energy"
        .. " lost %.4f in lbf, damper's work %.4f (rel. diff %.1e)", zeta, r.v_out / r.v_in, e, lost, -r.work,
        math.abs(lost + r.work) / lost))
      assert.is.rel_near(e, r.v_out / r.v_in, 1e-5)
      -- the trapezoid over 1e-5 s samples cuts the entry and exit intervals
      assert.is.rel_near(lost, -r.work, 2e-3)
    end)
  end

  it("leaves the other stops and the paper's runs alone (default: listing)", function()
    local p = hyd.presets.tm101644()
    assert.are.equal("listing", p.actuator.end_stop)
    local run = hyd.system(p):simulate{ command = 0.3 * S.step(0.2), t_end = 1.5 }
    assert.are.equal(0, run:max("fstop"))
    assert.are.equal(0, run:min("fstop"))
  end)

  it("needs a stiffness: refused by name without one", function()
    local p = hyd.presets.tm101644()
    p.actuator.end_stop = "compliant"
    local ok, err = pcall(hyd.system, p)
    assert.is_false(ok)
    assert.truthy(tostring(err):find('actuator.stop_stiffness = 0.0: expected > 0 with actuator.end_stop = "compliant"', 1, true), err)
    p.actuator.end_stop = "bouncy"
    ok, err = pcall(hyd.system, p)
    assert.is_false(ok)
    assert.truthy(tostring(err):find("actuator.end_stop", 1, true), err)
  end)
end)
