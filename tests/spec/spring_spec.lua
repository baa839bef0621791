-- spring_spec.lua: a spring and a damper to ground on the rod (load.spring_rate,
-- load.spring_x0, load.damping; src/model/load.c), derived here from the force
-- balance with the load's terms:
--   M xddot = PCAP ACAP - PROD AROD - KFV xdot - W - k (x - x_s) - c_d xdot + FCF.
-- Under section 2.5's assumptions the chambers are sealed at the operating point,
-- so the two pressure equations give a hydraulic stiffness B (Ac^2/Vc + Ar^2/Vr)
-- in parallel with the spring:
--   M s^2 + (KFV + c_d) s + B (Ac^2/Vc + Ar^2/Vr) + k = 0,
-- W_N^2 = (B (Ac^2/Vc + Ar^2/Vr) + k) / M, zeta = (KFV + c_d) / (2 W_N M).
require "helpers"
local hyd = require "hyd"
local S = hyd.signal

local function preset(k, xs, cd)
  local p = hyd.presets.tm101644()
  p.load.spring_rate, p.load.spring_x0, p.load.damping = k, xs or 0, cd or 0
  return p
end

local function figures(p, x)
  local a = p.actuator
  local ac = math.pi / 4 * a.bore ^ 2
  local ar = ac - math.pi / 4 * a.rod ^ 2
  local vc, vr = ac * x, ar * (a.length - x)
  local m = (a.weight_piston + a.weight_load) / p.constants.g
  local wn = math.sqrt((p.fluid.bulk_modulus * (ac ^ 2 / vc + ar ^ 2 / vr) + p.load.spring_rate) / m)
  return wn, (a.viscous + p.load.damping) / (2 * wn * m), ac, ar, m
end

local function relerr(a, b) return math.abs(a - b) / math.abs(b) end

describe("a load spring and damper", function()
  for _, c in ipairs { { k = 5e3, x = 8.5 }, { k = 5e4, x = 4, cd = 30 }, { k = 2e5, x = 12, cd = 200 } } do
    it(("shift the hydraulic mode: W_N^2 = (B (Ac^2/Vc + Ar^2/Vr) + k)/M (k = %g lbf/in, x = %g in)")
        :format(c.k, c.x), function()
      -- relaxed at the operating point (and where a run would start): the
      -- static pressures stay those of the weight alone
      local p = preset(c.k, c.x, c.cd)
      p.actuator.x0 = c.x
      local lin = hyd.system(p):linearize{ x = c.x, paper_assumptions = true }
      local wn, zeta = figures(p, c.x)
      local wn0 = figures(preset(0), c.x)
      assert.are.equal(1, #lin.modes)
      local mode = lin.modes[1]
      local ew, ez = relerr(mode.wn, wn), relerr(mode.zeta, zeta)
      print(("\n  k = %g lbf/in, c_d = %g, x = %g in: eigen wn %.6f rad/s, formula %.6f (err %.1e),"
        .. " without the spring %.3f; zeta %.6f vs %.6f (err %.1e)")
        :format(c.k, c.cd or 0, c.x, mode.wn, wn, ew, wn0, mode.zeta, zeta, ez))
      assert.is_true(ew <= 1e-6)
      assert.is_true(ez <= 1e-6)
      assert.is_true(mode.wn > wn0 * (1 + 1e-4))        -- the spring is seen
      assert.is.rel_near(wn, lin.paper.wn, 1e-12)
      assert.is.rel_near(zeta, lin.paper.zeta, 1e-12)
    end)
  end

  it("are held by the trim: the chambers carry W + k (x - x_s) at rest", function()
    local p = preset(200, 6)
    local _, _, ac, ar = figures(p, 10)
    for _, x in ipairs { 3, 6, 10 } do
      local st = hyd.system(p):trim{ x = x }
      local w = p.actuator.weight_piston + p.actuator.weight_load
      assert.is.near(w + 200 * (x - 6), st.pcap * ac - st.prod * ar, 1e-8)
      assert.is.near(p.supply.pressure, st.pcap + st.prod, 1e-9)
    end
  end)

  it("are balanced by INITIAL, and the columns show -k (x - x_s) and -c_d xdot", function()
    local p = preset(300, 2, 40)
    p.actuator.x0 = 5                         -- the spring pulls back with 900 lbf
    local sys = hyd.system(p)
    local rest = sys:simulate{ command = 0, t_end = 0.2 }
    assert.are.equal(5, rest:max("x"))
    assert.are.equal(5, rest:min("x"))
    assert.are.equal(-900, rest:max("fspring"))
    local run = sys:simulate{ command = 0.3 * (S.step(0.05) - S.step(0.25)), t_end = 0.6 }
    local x, xd, fs, fd = run:get("x"), run:get("xdot"), run:get("fspring"), run:get("fdamp")
    for i = 1, #x, 17 do
      assert.is.near(-300 * (x[i] - 2), fs[i], 1e-9)
      assert.is.near(-40 * xd[i], fd[i], 1e-9)
    end
    assert.is_true(run:max("x") > 5.5)       -- it did move
  end)

  it("is refused when negative, by name", function()
    for _, bad in ipairs { { "spring_rate", -1 }, { "damping", -0.5 }, { "spring_x0", 0 / 0 } } do
      local p = preset(0)
      p.load[bad[1]] = bad[2]
      local ok, err = pcall(hyd.system, p)
      assert.is_false(ok)
      assert.truthy(tostring(err):find("load." .. bad[1], 1, true), err)
    end
  end)
end)
