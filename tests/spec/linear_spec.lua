-- linear_spec.lua: sys:linearize / sys:trim / lin:bode (issue 4).
--   * under paper_assumptions the eigenvalues give eq. (25)'s W_N and eq. (26)'s xi,
--     both computed here from the preset's fields, and the spool pole is -1/tau;
--   * the listing's piston leakage dominates the damping of the full model;
--   * the nonlinear simulation, driven by a small sine, agrees with lin:bode;
--   * bad operating points and options are errors that say what is wrong.
require "helpers"
local hyd = require "hyd"

local STROKE = { 1, 4, 8.5, 12, 16 }

-- Section 2.5's figures from a parameter table, independently of hyd.linear.
local function eq25_26(p, x)
  local a = p.actuator
  local ac = math.pi / 4 * a.bore ^ 2                      -- cap side
  local ar = ac - math.pi / 4 * a.rod ^ 2                   -- rod side (annulus)
  local vc, vr = ac * x, ar * (a.length - x)
  local m = (a.weight_piston + a.weight_load) / p.constants.g
  local wn = math.sqrt(p.fluid.bulk_modulus / m * (ar ^ 2 / vr + ac ^ 2 / vc))   -- (25)
  return wn, a.viscous / (2 * wn * m), m                                           -- (26)
end

local function relerr(a, b) return math.abs(a - b) / math.abs(b) end

describe("sys:linearize with paper_assumptions", function()
  local p = hyd.presets.tm101644()
  local sys = hyd.system(p)
  local tau = 1 / (2 * math.pi * 25)                        -- Table I: 25 Hz

  for _, x in ipairs(STROKE) do
    it(("gives eq. (25)'s W_N and eq. (26)'s xi at x = %g in"):format(x), function()
      local lin = sys:linearize{ x = x, paper_assumptions = true }
      local wn, zeta = eq25_26(p, x)
      assert.are.equal(1, #lin.modes)
      local mode = lin.modes[1]
      local ew, ez = relerr(mode.wn, wn), relerr(mode.zeta, zeta)
      print(("  x = %4g in: eigen wn %.6f rad/s, eq.25 %.6f (err %.1e); eigen zeta %.7f, eq.26 %.7f (err %.1e)")
        :format(x, mode.wn, wn, ew, mode.zeta, zeta, ez))
      assert.is_true(ew < 1e-3, ("wn %.9g vs eq. (25) %.9g"):format(mode.wn, wn))
      assert.is_true(ez < 5e-3, ("zeta %.9g vs eq. (26) %.9g"):format(mode.zeta, zeta))
      assert.is.rel_near(2 * math.pi * mode.hz, mode.wn, 1e-12)
      -- lin.paper reports the same figures
      assert.is.rel_near(wn, lin.paper.wn, 1e-12)
      assert.is.rel_near(zeta, lin.paper.zeta, 1e-12)
    end)
  end

  it("has the spool pole at -1/tau, tau = 1/(2 pi 25 Hz)", function()
    for _, x in ipairs(STROKE) do
      local lin = sys:linearize{ x = x, paper_assumptions = true }
      local best
      for _, r in ipairs(lin.real_poles) do
        if not best or math.abs(r.pole + 1 / tau) < math.abs(best.pole + 1 / tau) then best = r end
      end
      assert.is.rel_near(-1 / tau, best.pole, 1e-6)
      assert.is.rel_near(tau, best.tau, 1e-6)
      assert.is.rel_near(tau, lin.paper.tau, 1e-12)
    end
  end)

  it("drops the accumulator (constant supply pressure) and keeps the listing's states", function()
    local lin = sys:linearize{ x = 8.5, paper_assumptions = true }
    assert.are.same({ "yv", "x", "xdot", "pcap", "prod" }, lin.states)
    assert.are.equal(5, #lin.A)
    assert.are.equal(6, #sys:linearize{ x = 8.5 }.states)
  end)
end)

describe("sys:linearize on the listing variant, without paper_assumptions", function()
  local p = hyd.presets.tm101644{ variant = "listing" }

  it("has leakage damping far larger than the viscous part", function()
    local lin = hyd.system(p):linearize{ x = 8.5 }
    local _, viscous = eq25_26(p, 8.5)
    local total = lin.modes[1].zeta
    print(("  listing, x = 8.5 in: zeta %.4f with KQACT = %g, viscous part (eq. 26) %.4f: %.1f x")
      :format(total, p.actuator.leakage, viscous, total / viscous))
    assert.is_true(total > 5 * viscous)
    -- and it is the leakage: without it the full model is back at eq. (26)
    p.actuator.leakage = 0
    local dry = hyd.system(p):linearize{ x = 8.5 }
    assert.is_true(relerr(dry.modes[1].zeta, viscous) < 5e-3)
  end)
end)

-- Least squares fit of y(t) ~ a sin(wt) + b cos(wt) + c + d (t - t_mid) over the
-- samples with t0 <= t < t1; returns amplitude and phase (deg) of the sine part.
local function fit_sine(t, y, f, t0, t1)
  local w, tm = 2 * math.pi * f, (t0 + t1) / 2
  local N, r = {}, {}
  for i = 1, 4 do N[i], r[i] = { 0, 0, 0, 0 }, 0 end
  for k = 1, #t do
    if t[k] >= t0 - 1e-9 and t[k] < t1 - 1e-9 then
      local v = { math.sin(w * t[k]), math.cos(w * t[k]), 1, t[k] - tm }
      for i = 1, 4 do
        r[i] = r[i] + v[i] * y[k]
        for j = 1, 4 do N[i][j] = N[i][j] + v[i] * v[j] end
      end
    end
  end
  for i = 1, 4 do                                   -- Gauss-Jordan on the normal equations
    for j = 1, 4 do
      if j ~= i then
        local q = N[j][i] / N[i][i]
        for k = i, 4 do N[j][k] = N[j][k] - q * N[i][k] end
        r[j] = r[j] - q * r[i]
      end
    end
  end
  local a, b = r[1] / N[1][1], r[2] / N[2][2]
  return math.sqrt(a * a + b * b), math.deg(math.atan(b, a))
end

local function wrap180(d) return (d + 180) % 360 - 180 end

describe("the nonlinear model against lin:bode", function()
  -- Deadband 0 (issue 4), leakage 0 (Table I already has none). Coulomb friction
  -- and sticking are turned off: they are what the linearisation drops (at rest
  -- the friction force is zero and has no slope), and with a 0.005 command they
  -- dominate: the piston sticks at every velocity reversal, and the response
  -- comes out 14 % low and 17 deg late at 14 Hz, 94 % low at 40 Hz. The pipe
  -- losses stay on: K Q|Q| has no slope at Q = 0 and is < 0.3 psi at these
  -- flows (turning them off changes nothing in the 4th digit).
  local p = hyd.presets.tm101644()
  p.valve.deadband = 0
  p.actuator.leakage = 0
  p.actuator.coulomb, p.actuator.stick_force = 0, 0
  p.actuator.x0 = 8.5
  local sys = hyd.system(p)
  local A = 0.005

  -- The valve's flow gain depends on the opening direction. At rest at 8.5 in
  -- PCAP = 1463 and PROD = 1537 psig (PCAP + PROD = Ps = 3000). Opening positive
  -- feeds the cap through sqrt(Ps - PCAP) = sqrt(1537) and drains the rod through
  -- sqrt(PROD - Pret) = sqrt(1512); opening negative, sqrt(Ps - PROD) = sqrt(1463)
  -- and sqrt(PCAP - Pret) = sqrt(1438). So direction = 1 and direction = -1
  -- linearise to velocity gains 2.5 % apart, with the same poles; the sine spends
  -- half of each cycle on either side, and its fundamental sees their average.
  -- (Against one side alone the simulation is 1.5 % low or 1 % high at 3 Hz.)
  -- What remains (-1.6 % at 14 Hz) shrinks with the amplitude (-0.15 % with
  -- A = 0.0005): the square-root law's curvature, not a linearisation error.
  local lp, lm = sys:linearize{ x = 8.5, direction = 1 }, sys:linearize{ x = 8.5, direction = -1 }

  local function linear_xdot(f)
    local re, im = 0, 0
    for _, lin in ipairs{ lp, lm } do
      local b = lin:bode{ f }.xdot
      local mag, ph = 10 ^ (b.mag_db[1] / 20), math.rad(b.phase_deg[1])
      re, im = re + mag * math.cos(ph) / 2, im + mag * math.sin(ph) / 2
    end
    return math.sqrt(re * re + im * im), math.deg(math.atan(im, re))
  end

  it("puts W_N near 16.4 Hz at 8.5 in", function()
    assert.is.near(16.4, lp.modes[1].hz, 0.05)
  end)

  -- below, near and above W_N
  for _, f in ipairs{ 3, 14, 40 } do
    it(("agrees in amplitude (5 %%) and phase (5 deg) at %g Hz"):format(f), function()
      -- 2 s for the transient (1/(zeta wn) = 0.21 s), then 1 s = f whole periods
      local t_end = 3
      local run = sys:simulate{
        command = function(t) return A * math.sin(2 * math.pi * f * t) end,
        t_end = t_end, output_dt = 1 / (50 * f), solver = { rtol = 1e-8 } }
      assert.are.equal("ok", run.status)
      assert.is_true(run:max("stuck") == 1 and run:at(t_end, "stuck") == 0)
      local amp, phase = fit_sine(run:get("t"), run:get("xdot"), f, t_end - 1, t_end)
      local gmag, gph = linear_xdot(f)
      local ratio, dphase = amp / A / gmag, wrap180(phase - gph)
      print(("  %2g Hz: xdot/ycmd simulated %.3f in/s at %8.3f deg, linear %.3f at %8.3f deg:"
        .. " ratio %.4f, phase %+.3f deg"):format(f, amp / A, phase, gmag, gph, ratio, dphase))
      assert.is.near(1, ratio, 0.05)
      assert.is.near(0, dphase, 5)
    end)
  end
end)

describe("scripts/linear.lua", function()
  for _, variant in ipairs{ "table1", "listing" } do
    it(("prints the pole table and writes out/bode.csv (%s)"):format(variant), function()
      local h = require "helpers"
      local r = h.hydlua{ h.path("scripts/linear.lua"), "--variant", variant }
      assert.are.equal("", r.stderr)
      assert.are.equal(0, r.code)
      for _, x in ipairs(STROKE) do
        assert.matches(("x = %g in, paper assumptions"):format(x), r.stdout, 1, true)
        assert.matches(("x = %g in, full model"):format(x), r.stdout, 1, true)
      end
      assert.matches("eq.(25) W_N", r.stdout, 1, true)
      local f = assert(io.open(r.cwd .. "/out/bode.csv"))
      local lines = {}
      for l in f:lines() do lines[#lines + 1] = l end
      f:close()
      assert.matches("^f %[Hz%],x_mag %[dB%],x_phase %[deg%],xdot_mag", lines[1])
      local n = tonumber(r.stdout:match("(%d+) frequencies%)"))
      assert.are.equal(1 + n, #lines)
      assert.is_true(n > 121)                   -- 0.1-100 Hz, 40 per decade, + each mode's
    end)
  end
end)

describe("bad operating points and options", function()
  local sys = hyd.system(hyd.presets.tm101644())

  it("x outside the stroke is an error that says so", function()
    for _, x in ipairs{ 0.2, 0.5, 16.5, 17, -1 } do
      assert.error_matches(function() sys:linearize{ x = x } end, "outside the stroke")
      assert.error_matches(function() sys:trim{ x = x } end, "outside the stroke")
      assert.error_matches(function() sys:linearize{ x = x, paper_assumptions = true } end,
        "outside the stroke")
    end
  end)

  it("a command that opens the valve has no equilibrium", function()
    for _, u in ipairs{ 0.1, -0.05, 0.3 } do
      assert.error_matches(function() sys:linearize{ x = 8.5, ycmd = u } end, "no equilibrium")
      assert.error_matches(function() sys:trim{ x = 8.5, ycmd = u } end, "no equilibrium")
    end
    -- with zero overlap any nonzero command opens it
    assert.error_matches(function() sys:linearize{ x = 8.5, ycmd = 0.01, paper_assumptions = true } end,
      "no equilibrium")
    -- inside the deadband there is one
    assert.are.equal(0.01, sys:trim{ x = 8.5, ycmd = 0.01 }.yv)
  end)

  it("an unknown option or a bad value is an error", function()
    assert.error_matches(function() sys:linearize{ x = 8.5, bogus = 1 } end, "unknown option 'bogus'")
    assert.error_matches(function() sys:trim{ x = 8.5, bogus = 1 } end, "unknown option 'bogus'")
    assert.error_matches(function() sys:linearize{} end, "operating position")
    assert.error_matches(function() sys:linearize{ x = 8.5, direction = 0 } end, "direction")
    assert.error_matches(function() sys:linearize(8.5) end, "table")
  end)

  it("lin:bode rejects non-increasing and non-positive frequencies", function()
    local lin = sys:linearize{ x = 8.5, paper_assumptions = true }
    assert.error_matches(function() lin:bode{ 1, 1 } end, "increase")
    assert.error_matches(function() lin:bode{ 2, 1 } end, "increase")
    assert.error_matches(function() lin:bode{ 0, 1 } end, "> 0")
    assert.error_matches(function() lin:bode{ -1 } end, "> 0")
    assert.error_matches(function() lin:bode{} end, "frequencies")
    local b = lin:bode(hyd.linear.logspace(0.1, 100, 20))
    assert.are.equal(61, #b.f_hz)
    -- eq. (23) has a free integrator: X/Ycmd starts at -90 deg
    assert.is.near(-90, b.x.phase_deg[1], 1)
  end)
end)
