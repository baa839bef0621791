-- friction_spec.lua: the optional Stribeck curve (actuator.stribeck_velocity v_s;
-- src/model/load.c, hyd_friction_sliding). A moving piston's friction is
--   FCF = -sign(motion) (FCOL + (FSTK - FCOL) exp(-(XDOT/v_s)^2)),
-- the listing's constant FCOL for v_s = 0. The stick/slip events stay exact:
-- a stuck piston under a ramped load_force breaks free at |FTOTL| = FSTK, i.e. at
-- t_b = t0 + FSTK/r (the chambers are sealed and x cannot move while stuck, so
-- FTOTL is the ramp; load_spec.lua). Right after breakaway the friction is FSTK,
-- so M xddot = r (t - t_b) + O((t - t_b)^2 ...): xdot(t_b + tau) = r tau^2 / (2 M),
-- where the listing's constant FCOL gives (FSTK - FCOL) tau / M + r tau^2 / (2 M).
require "helpers"
local hyd = require "hyd"
local S = hyd.signal

local P = hyd.presets.tm101644()
local A = P.actuator
local M = (A.weight_piston + A.weight_load) / P.constants.g
local VS = 0.5            -- in/s

local function system(vs)
  local p = hyd.presets.tm101644()
  p.actuator.x0 = 8
  p.actuator.stribeck_velocity = vs
  return hyd.system(p)
end

describe("Stribeck friction", function()
  local r, t0 = 500, 0.1
  local tb = t0 + A.stick_force / r
  local lf = r * S.ramp(t0)
  local function at(sys, t_end)
    return sys:simulate{ command = 0, t_end = t_end, output_dt = t_end / 4, load_force = lf,
      solver = { rtol = 1e-10 } }
  end

  it("keeps the break-free event exact: at t0 + FSTK/r", function()
    local sys = system(VS)
    local lo, hi = tb - 1e-3, tb + 1e-3
    for _ = 1, 45 do
      local mid = 0.5 * (lo + hi)
      if at(sys, mid):at(mid, "stuck") == 1 then lo = mid else hi = mid end
    end
    print(string.format("\n  Stribeck v_s = %g in/s: break free at %.12f s, predicted %.12f s (error %.1e s)", VS, hi, tb, hi - tb))
    assert.is_true(math.abs(hi - tb) <= 1e-11)
  end)

  it("leaves from rest without the jump in acceleration (FSTK - FCOL)/M", function()
    local tau = 1e-3
    local with = at(system(VS), tb + tau):at(tb + tau, "xdot")
    local without = at(system(0), tb + tau):at(tb + tau, "xdot")
    local want_with = r * tau ^ 2 / (2 * M)
    local want_without = (A.stick_force - A.coulomb) * tau / M + want_with
    print(string.format("\n  xdot %g s after breakaway: Stribeck %.4g in/s (r tau^2/2M = %.4g), constant FCOL %.4g in/s"
      .. " (%.4g)", tau, with, want_with, without, want_without))
    assert.is.rel_near(want_with, with, 0.05)
    assert.is.rel_near(want_without, without, 0.01)
  end)

  it("slides with FCOL + (FSTK - FCOL) exp(-(xdot/v_s)^2) against the motion", function()
    local run = system(VS):simulate{ command = 0.3 * (S.step(0.2) - S.step(0.7)), t_end = 1 }
    local xd, fcf, st = run:get("xdot"), run:get("fcf"), run:get("stuck")
    local n, fast, slow = 0, false, false
    for i = 1, #xd do
      if st[i] == 0 and xd[i] ~= 0 then
        local want = -(xd[i] > 0 and 1 or -1) * (A.coulomb + (A.stick_force - A.coulomb) * math.exp(-(xd[i] / VS) ^ 2))
        assert.is.near(want, fcf[i], 1e-9)
        n = n + 1
        fast = fast or math.abs(xd[i]) > 5 * VS
        slow = slow or math.abs(xd[i]) < VS
      end
    end
    assert.is_true(n > 100 and fast and slow)
  end)

  it("is off at 0 (the paper's runs) and refused when negative, by name", function()
    assert.are.equal(0, P.actuator.stribeck_velocity)
    local p = hyd.presets.tm101644()
    p.actuator.stribeck_velocity = -1
    local ok, err = pcall(hyd.system, p)
    assert.is_false(ok)
    assert.truthy(tostring(err):find("actuator.stribeck_velocity = -1: expected a finite number >= 0", 1, true), err)
  end)
end)
