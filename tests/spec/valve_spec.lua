-- valve_spec.lua: the servovalve's spool dynamics (src/model/valve.c,
-- docs/MODEL.md section 10): valve.order = 2 with valve.wn_hz, valve.zeta, and the
-- spool velocity limit valve.rate_limit (a root-found switch).
--
-- Expected values come from the equations, not from runs:
--   order 2: YV'' = wn^2 (YCMD - YV) - 2 zeta wn YV', so a step of height h from
--     rest peaks at t0 + pi/wd, wd = wn sqrt(1 - zeta^2), at h (1 + exp(-pi zeta /
--     sqrt(1 - zeta^2))), and the linearisation has the poles -zeta wn +- i wd;
--   order 1 limited at R: YV' = min(R, (YCMD - YV)/TAU), so after a step h at t0
--     YV = R (t - t0) until (h - YV)/TAU = R, at tr = t0 + (h - R TAU)/R, and
--     then YV = h - R TAU exp(-(t - tr)/TAU).
local hyd = require "hyd"
local S = hyd.signal

local WN_HZ, ZETA, H, T0 = 60, 0.3, 0.3, 0.1

local function second_order(edit)
  local p = hyd.presets.tm101644()
  p.valve.order, p.valve.wn_hz, p.valve.zeta = 2, WN_HZ, ZETA
  if edit then edit(p) end
  return p
end

-- hyd.system(p) refuses p with a message containing text
local function refused(p, text) require("helpers").raises(text, hyd.system, p) end

describe("valve.order = 2", function()
  local wn = 2 * math.pi * WN_HZ
  local wd = wn * math.sqrt(1 - ZETA ^ 2)

  it("steps with the overshoot and peak time of wn and zeta", function()
    local r = hyd.system(second_order()):simulate{ command = H * S.step(T0), t_end = 0.12,
      output_dt = 1e-5 }
    local t, yv, yvdot = r:get("t"), r:get("yv"), r:get("yvdot")
    -- the peak: where the spool velocity crosses 0 downward, interpolated
    local tp, peak
    for i = 2, #t do
      if t[i] > T0 and yvdot[i - 1] > 0 and yvdot[i] <= 0 then
        tp = t[i - 1] + (t[i] - t[i - 1]) * yvdot[i - 1] / (yvdot[i - 1] - yvdot[i])
        peak = math.max(yv[i - 1], yv[i])
        break
      end
    end
    assert.is_not_nil(tp)
    local want_tp = math.pi / wd
    local want_os = math.exp(-math.pi * ZETA / math.sqrt(1 - ZETA ^ 2))
    print(string.format("valve_spec: peak time %.9f s (formula %.9f), overshoot %.7f (formula %.7f)",
      tp - T0, want_tp, peak / H - 1, want_os))
    assert.is.near(want_tp, tp - T0, 1e-6)
    -- the sampled maximum is within 1e-5 s of the peak: (wd 1e-5)^2/2 of the amplitude
    assert.is.near(want_os, peak / H - 1, 1e-5)
  end)

  it("linearises to the pole pair -zeta wn +- i wd, and the state yvdot", function()
    local lin = hyd.system(second_order()):linearize{ x = 8.0 }
    assert.are.same({ "yv", "x", "xdot", "pcap", "prod", "delvol", "yvdot" }, lin.states)
    local found = 0
    for _, pl in ipairs(lin.poles) do
      if math.abs(pl.re + ZETA * wn) < 1e-6 * wn and math.abs(math.abs(pl.im) - wd) < 1e-6 * wn then
        found = found + 1
      end
    end
    assert.are.equal(2, found)
  end)

  it("leaves the default preset with today's six states", function()
    local lin = hyd.system(hyd.presets.tm101644()):linearize{ x = 8.0 }
    assert.are.same({ "yv", "x", "xdot", "pcap", "prod", "delvol" }, lin.states)
    assert.are.equal(6, #lin.A)
    local tr = hyd.system(hyd.presets.tm101644()):trim{ x = 8.0 }
    assert.is_nil(tr.yvdot)
  end)

  it("is refused by name: order 3, order 2 without wn_hz or zeta", function()
    local p = hyd.presets.tm101644(); p.valve.order = 3
    refused(p, "valve.order = 3: expected 1 or 2")
    refused(second_order(function(q) q.valve.wn_hz = 0 end), "valve.wn_hz = 0")
    refused(second_order(function(q) q.valve.zeta = 0 end), "valve.zeta = 0")
    p = hyd.presets.tm101644(); p.valve.rate_limit = -1
    refused(p, "valve.rate_limit = -1")
  end)
end)

describe("valve.rate_limit", function()
  local R = 5.0

  for _, solver in ipairs({ { method = "bdf", rtol = 1e-9 }, { method = "adams", rtol = 1e-9 },
    { method = "rk4", dt = 1e-4 } }) do
    it("order 1 (" .. solver.method .. "): ramps at R, released where (YCMD - YV)/TAU = R", function()
      local p = hyd.presets.tm101644(); p.valve.rate_limit = R
      local sys = hyd.system(p)
      local tau = sys:derived().tau
      local tr = T0 + (H - R * tau) / R
      local r = sys:simulate{ command = H * S.step(T0), t_end = 0.3, output_dt = 1e-3, solver = solver }
      assert.are.equal("ok", r.status)
      local t, yv, yvdot = r:get("t"), r:get("yv"), r:get("yvdot")
      local worst_ramp, worst_exp, n_ramp = 0, 0, 0
      for i = 1, #t do
        assert.is_true(math.abs(yvdot[i]) <= R * (1 + 1e-12), "t = " .. t[i])
        if t[i] > T0 + 1e-9 and t[i] < tr - 1e-9 then
          n_ramp = n_ramp + 1
          worst_ramp = math.max(worst_ramp, math.abs(yv[i] - R * (t[i] - T0)))
          assert.are.equal(R, yvdot[i])
        elseif t[i] > tr + 1e-9 then
          worst_exp = math.max(worst_exp, math.abs(yv[i] - (H - R * tau * math.exp(-(t[i] - tr) / tau))))
        end
      end
      assert.is_true(n_ramp >= 50)
      assert.is_true(worst_ramp < 1e-9, "ramp off by " .. worst_ramp)
      assert.is_true(worst_exp < 1e-6, "lag off by " .. worst_exp)
    end)
  end

  it("order 2: the spool velocity stops at R and stays there, exactly", function()
    local r = hyd.system(second_order(function(p) p.valve.rate_limit = R end))
      :simulate{ command = H * S.step(T0), t_end = 0.3, output_dt = 1e-3 }
    assert.are.equal("ok", r.status)
    local plateau = 0
    for _, v in ipairs(r:get("yvdot")) do
      assert.is_true(math.abs(v) <= R * (1 + 1e-12))
      if v == R then plateau = plateau + 1 end
    end
    assert.is_true(plateau >= 40)   -- about (H / R) s of 1e-3 s samples
    -- unlimited, the same spool reaches far faster than R
    local free = hyd.system(second_order()):simulate{ command = H * S.step(T0), t_end = 0.3,
      output_dt = 1e-4 }
    assert.is_true(free:max("yvdot") > 10 * R)
  end)
end)
