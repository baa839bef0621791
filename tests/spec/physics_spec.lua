-- physics_spec.lua: the physics of NASA TM-101644 as hydlua simulates it.
--
-- Every expected value here is derived in this file from the paper's equations
-- (section 2) and the preset's parameters (the inputs), never read back from the
-- model: steady orifice flow and force balance (eqs. 9, 11-13, 19-22), the
-- isentropic accumulator (eqs. 14-18), the hydraulic natural frequency (eq. 25),
-- and section 4's story of the three cases. sys:derived() is not used.
--
-- Runs are shared: each is computed once, on first use (a case-1 run takes a
-- few ms), with output every 1 ms.
local hyd = require "hyd"
local S = hyd.signal

-- --- the system, from the preset's parameters -----------------------------------

local P = hyd.presets.tm101644()          -- Table I (no leakage), section 4's runs
local act, valve, pipe = P.actuator, P.valve, P.piping
local ATM = P.constants.atm

local ACAP = math.pi / 4 * act.bore ^ 2                    -- cap-side piston area, in^2
local AROD = ACAP - math.pi / 4 * act.rod ^ 2              -- rod-side (annulus) area, in^2
local FSTAT = act.weight_piston + act.weight_load          -- weight of piston and load, lbf
local MASS = FSTAT / P.constants.g                         -- moving mass, lbf s^2/in
local KV = 3.85 * valve.rated_flow / math.sqrt(valve.rated_dp)   -- eq. (13), in^4/(s lbf^0.5)
local X0 = act.stroke_min          -- IX = 0 lies below ALL: the X integrator starts at ALL

-- Accumulator, eqs. (14)-(18). The 5 gal are charged with gas at PN2CHG and then
-- (slowly, isothermally) compressed by the oil to the system pressure: that is
-- the initial gas volume. From there the gas is isentropic. The oil delivered
-- (delvol) leaves the accumulator, so the gas volume grows by delvol (the
-- printed eq. (18) has V_tot - integral Q, a sign slip; the listing's VOLN2 =
-- VLN20 + DELVOL and section 4.1's falling supply pressure agree with this).
local P_SYS_ABS = P.supply.pressure + ATM
local VGAS0 = P.accumulator.volume * P.constants.in3_per_gal * P.accumulator.precharge / P_SYS_ABS
local function pacc_of(delvol)
  return P_SYS_ABS * (VGAS0 / (VGAS0 + delvol)) ^ P.accumulator.gamma - ATM
end

-- --- commands (Table I) and runs ---------------------------------------------------

local CASE1 = 0.3 * (S.step(0.2) - S.step(0.7))                                  -- step
local CASE2 = 1.5 * (S.ramp(0.2) - S.ramp(0.4) - S.ramp(0.6) + S.ramp(0.8))      -- steep ramp
local CASE3 = 0.6 * (S.ramp(0.1) - S.ramp(0.6) - S.ramp(0.7) + S.ramp(1.2))      -- shallow ramp
local T_OPEN, T_CLOSE = 0.2, 0.7       -- case 1: the step's edges

local function simulate(params, command, t_end, rtol)
  local run = hyd.system(params):simulate{
    command = command, t_end = t_end, output_dt = 1e-3, solver = { rtol = rtol or 1e-6 },
  }
  assert(run.status == "ok", "simulation failed: " .. tostring(run.message))
  return run
end

local function lazy(make)
  local value
  return function()
    if value == nil then value = make() end
    return value
  end
end

local case1 = lazy(function() return simulate(P, CASE1, 1.0) end)
local case1_long = lazy(function() return simulate(P, CASE1, 3.0) end)

-- Columns of a run as arrays, fetched once per run.
local columns = setmetatable({}, { __mode = "k" })
local function col(run, name)
  local c = columns[run]
  if not c then c = {}; columns[run] = c end
  if not c[name] then c[name] = run:get(name) end
  return c[name]
end

local function fmt(v) return string.format("%.7g", v) end

-- assert |actual - expected| <= rtol |expected|, saying what was compared.
local function assert_rel(expected, actual, rtol, what)
  assert(math.abs(actual - expected) <= rtol * math.abs(expected),
    string.format("%s: expected %s, got %s (relative difference %.3g > %.3g)", what,
      fmt(expected), fmt(actual), math.abs(actual - expected) / math.abs(expected), rtol))
end

-- Index of the sample at time t (samples every 1 ms from 0).
local function index_at(run, t)
  local ts = col(run, "t")
  local i = math.floor(t / 1e-3 + 0.5) + 1
  assert(math.abs(ts[i] - t) < 1e-9, "no sample at t = " .. t)
  return i
end

-- Bisection on a function decreasing through zero in [lo, hi].
local function bisect(f, lo, hi)
  assert(f(lo) > 0 and f(hi) < 0, "root not bracketed")
  for _ = 1, 200 do
    local mid = 0.5 * (lo + hi)
    if f(mid) > 0 then lo = mid else hi = mid end
  end
  return 0.5 * (lo + hi)
end

-- Steady velocity with the valve held open at Y and supply pressure psup:
--   cap:   ACAP v = Y KV sqrt(psup - Ksup Q^2 - Kcap Q^2 - Pcap),  Q  = ACAP v
--   rod:   AROD v = Y KV sqrt(Prod - Krod Qr^2 - Kret Qr^2 - Pret), Qr = AROD v
--   force: Pcap ACAP - Prod AROD - KFV v - FSTAT - FCOL = 0          (eq. 9, moving +)
-- For a given v the flow equations give Pcap and Prod; the net force falls with v.
local function steady_velocity(y, psup)
  local function net_force(v)
    local q, qr = ACAP * v, AROD * v
    local pcap = psup - (pipe.k_supply + pipe.k_cap) * q ^ 2 - (q / (y * KV)) ^ 2
    local prod = P.supply.return_pressure + (pipe.k_rod + pipe.k_return) * qr ^ 2 + (qr / (y * KV)) ^ 2
    return pcap * ACAP - prod * AROD - act.viscous * v - FSTAT - act.coulomb
  end
  -- At the no-load speed Y KV sqrt(psup) / ACAP the cap pressure would be < 0.
  return bisect(net_force, 0, y * KV * math.sqrt(psup) / ACAP)
end

-- Times where xdot changes sign between samples in (t0, t1), linearly interpolated.
local function zero_crossings(run, t0, t1)
  local t, v = col(run, "t"), col(run, "xdot")
  local z = {}
  for i = 2, #t do
    if t[i - 1] > t0 and t[i] < t1 and v[i - 1] ~= 0 and v[i] ~= 0
        and (v[i - 1] < 0) ~= (v[i] < 0) then
      z[#z + 1] = t[i - 1] + v[i - 1] / (v[i - 1] - v[i]) * (t[i] - t[i - 1])
    end
  end
  return z
end

-- --- 1. ------------------------------------------------------------------------------

describe("case 1, valve held open: steady velocity from orifice flow and force balance", function()
  -- The spool has settled (tau = 6.4 ms; 0.1 s is 16 time constants), so the
  -- metering opening is Y = DEAD(-DBAND, DBAND, 0.3) = 0.3 - DBAND.
  local Y = 0.3 - valve.deadband

  for _, t in ipairs { 0.3, 0.45, 0.6 } do
    it(string.format("matches the run's xdot at t = %.2f s", t), function()
      local run = case1()
      -- Supply pressure: the isentropic law at the volume swept so far (the oil the
      -- accumulator has delivered is what the cap chamber took in).
      local psup = pacc_of(ACAP * (run:at(t, "x") - run:at(T_OPEN, "x")))
      local v_ss = steady_velocity(Y, psup)
      -- 2 %: the run is only quasi-steady: the inertia M dv/dt (about 7 lbf of the
      -- ~2000 lbf balance) and the compressibility flow (V/B) dP/dt are neglected here.
      assert_rel(v_ss, run:at(t, "xdot"), 0.02, "steady velocity, in/s")
    end)
  end
end)

-- --- 2. ------------------------------------------------------------------------------

describe("case 1 peak flows (section 4.1: about +15 GPM cap, about -7 GPM rod)", function()
  it("peak cap-side flow is about +15 gpm", function()
    local q = case1():max("qcapg")
    -- +/-10 %: the paper reads the value off Figure 3c and says "about".
    assert(q >= 13.5 and q <= 16.5, "peak qcapg = " .. fmt(q) .. " gpm, expected 13.5..16.5")
  end)

  it("peak rod-side flow is about -7 gpm (out of the rod chamber)", function()
    local q = case1():min("qrodg")
    -- "about -7" read off Figure 3d; the area ratio puts it near -0.527 * 15.
    assert(q >= -8.5 and q <= -6.3, "peak qrodg = " .. fmt(q) .. " gpm, expected -8.5..-6.3")
  end)

  it("rod/cap flow ratio at the cap flow peak is -AROD/ACAP (the unequal areas)", function()
    local run = case1()
    local qc, tpk = run:max("qcapg")
    local qr = run:at(tpk, "qrodg")
    -- 1 %: both flows are the piston's swept flows, so the ratio is geometric.
    assert_rel(-AROD / ACAP, qr / qc, 0.01, "qrodg/qcapg at t = " .. fmt(tpk))
  end)
end)

-- --- 3. ------------------------------------------------------------------------------

describe("case 1 conservation: the accumulator delivers what the cap side sweeps", function()
  it("delvol = ACAP (x(t) - x(0.2)) while the valve is open, constant after it closes", function()
    local run = case1()
    local t, x, y = col(run, "t"), col(run, "x"), col(run, "y")
    local dv, qsup = col(run, "delvol"), col(run, "qsup")
    local x_open = run:at(T_OPEN, "x")
    local last_open
    for i = 1, #t do
      -- 1e-4 in^3: ten times the absolute tolerance of delvol at rtol 1e-6
      -- (1e-5 in^3), and ACAP times that of x (1e-6 in); both integrate the same flow.
      if y[i] > 0 then
        assert(math.abs(dv[i] - ACAP * (x[i] - x_open)) <= 1e-4, string.format(
          "t = %.3f: delvol = %s, ACAP (x - x(0.2)) = %s", t[i], fmt(dv[i]), fmt(ACAP * (x[i] - x_open))))
        last_open = i
      end
    end
    assert(last_open and t[last_open] > T_CLOSE, "the valve was never open until the close command")
    -- In the deadband QSUP = 0: no oil leaves the accumulator while the load rings.
    local closed = last_open + 1
    for i = closed, #t do
      assert(y[i] == 0 and qsup[i] == 0, "t = " .. t[i] .. ": valve not closed")
      assert(dv[i] == dv[closed], "t = " .. t[i] .. ": delvol changed with the valve closed")
    end
    -- The spool crossed DBAND between the last open and the first closed sample,
    -- with the piston still extending: delvol lies between the two swept volumes.
    assert(dv[closed] >= ACAP * (x[last_open] - x_open) - 1e-4
           and dv[closed] <= ACAP * (x[closed] - x_open) + 1e-4,
      "delvol after closing = " .. fmt(dv[closed]) .. " not between the swept volumes")
  end)

  it("the accumulator pressure is the isentropic law of delvol at every sample", function()
    local run = case1()
    local dv, pacc = col(run, "delvol"), col(run, "pacc")
    for i = 1, #dv do
      -- 1e-6 relative: the same algebraic law, evaluated independently.
      assert_rel(pacc_of(dv[i]), pacc[i], 1e-6, "pacc at delvol = " .. fmt(dv[i]))
    end
  end)
end)

-- --- 4. ------------------------------------------------------------------------------

describe("case 1 convergence in the solver tolerance", function()
  it("x agrees within 1e-4 in between rtol 1e-6, 1e-7, 1e-8, closer at each step", function()
    local runs = { case1(), simulate(P, CASE1, 1.0, 1e-7), simulate(P, CASE1, 1.0, 1e-8) }
    local function max_diff(a, b)
      local xa, xb = col(a, "x"), col(b, "x")
      assert(#xa == #xb, "different sample counts")
      local m = 0
      for i = 1, #xa do m = math.max(m, math.abs(xa[i] - xb[i])) end
      return m
    end
    local d1, d2 = max_diff(runs[1], runs[2]), max_diff(runs[2], runs[3])
    -- 1e-4 in: 100 times x's absolute tolerance at rtol 1e-6 (1e-6 in), for the
    -- error accumulated over ~700 steps and 14 events; the runs must converge.
    assert(d1 < 1e-4 and d2 < 1e-4, "max |dx| = " .. fmt(d1) .. ", " .. fmt(d2) .. " in")
    -- Both below 1e-8 in (x's atol at rtol 1e-8) counts as converged already.
    assert(d2 < d1 or (d1 < 1e-8 and d2 < 1e-8),
      "not converging: max |dx| = " .. fmt(d1) .. " then " .. fmt(d2) .. " in")
  end)
end)

-- --- 5. ------------------------------------------------------------------------------

describe("sticking (eq. 9: the breakaway force Fstk must be overcome at zero velocity)", function()
  local FSTK = act.stick_force

  it("the piston is stuck until the valve opens, and breaks away above Fstk", function()
    local run = case1_long()
    local t, st, x, xdot = col(run, "t"), col(run, "stuck"), col(run, "x"), col(run, "xdot")
    local ftotl = col(run, "ftotl")
    local i = 1
    while st[i] == 1 do i = i + 1 end
    -- Before the step (and at t = 0.2 itself, where the spool has not yet moved)
    -- nothing acts: the chamber pressures balance the weight.
    for k = 1, index_at(run, T_OPEN) do
      assert(st[k] == 1 and x[k] == X0 and xdot[k] == 0, "t = " .. t[k] .. ": moved before the step")
    end
    assert(t[i] > T_OPEN and t[i] < T_OPEN + 0.01,
      "first unstuck sample at t = " .. t[i] .. ", expected just after the step at 0.2")
    -- The force keeps rising after the breakaway (the spool is still opening), so
    -- the first sample after it sees at least Fstk (1e-6: the root's location tolerance).
    assert(math.abs(ftotl[i]) >= FSTK * (1 - 1e-6),
      "first unstuck sample: |ftotl| = " .. fmt(ftotl[i]) .. " lbf, expected >= Fstk")
  end)

  it("while stuck, x does not move and the net force stays within Fstk", function()
    local run = case1_long()
    local t, st, x, xdot = col(run, "t"), col(run, "stuck"), col(run, "x"), col(run, "xdot")
    local ftotl = col(run, "ftotl")
    local nstuck = 0
    for i = 1, #t do
      if st[i] == 1 then
        nstuck = nstuck + 1
        assert(xdot[i] == 0, "t = " .. t[i] .. ": stuck with xdot = " .. fmt(xdot[i]))
        -- 1e-6 relative: FIA = |FTOTL| - FSTK is located to solver tolerance.
        assert(math.abs(ftotl[i]) <= FSTK * (1 + 1e-6),
          "t = " .. t[i] .. ": stuck with |ftotl| = " .. fmt(ftotl[i]) .. " lbf > Fstk")
        -- Stuck: XDOT = 0 and XDDOT = (FTOTL - FTOTL)/M = 0, so x is exactly
        -- constant; 1e-12 in leaves room for roundoff in the output interpolation.
        if i > 1 and st[i - 1] == 1 then
          assert(math.abs(x[i] - x[i - 1]) <= 1e-12, "t = " .. t[i] .. ": x moved while stuck")
        end
      end
    end
    assert(nstuck > 0)
  end)

  it("after the valve closes the ringing dies and the piston sticks again", function()
    local run = case1_long()
    local t, st, xdot = col(run, "t"), col(run, "stuck"), col(run, "xdot")
    local moved = false
    for i = index_at(run, T_CLOSE), #t do
      if xdot[i] ~= 0 then moved = true end
      if t[i] >= 2.5 - 1e-9 then
        assert(st[i] == 1 and xdot[i] == 0,
          string.format("t = %.3f: stuck = %g, xdot = %s (still ringing)", t[i], st[i], fmt(xdot[i])))
      end
    end
    assert(moved, "no motion after the valve closed")
  end)
end)

-- --- 6. ------------------------------------------------------------------------------

describe("a command inside the deadband (DBAND = 2 %) produces no motion", function()
  local cmds = {
    { "constant 1.5 %", S.const(0.015) },
    { "step to +1.5 % at 0.2 s", 0.015 * S.step(0.2) },
    { "step to -1.5 % at 0.2 s", -0.015 * S.step(0.2) },
  }
  for _, c in ipairs(cmds) do
    it(c[1], function()
      local run = simulate(P, c[2], 1.0)
      local t, x, xdot, y = col(run, "t"), col(run, "x"), col(run, "xdot"), col(run, "y")
      for i = 1, #t do
        -- Exactly: Y = DEAD(...) = 0, so no flow, no pressure change, no force.
        assert(x[i] == X0 and xdot[i] == 0 and y[i] == 0,
          string.format("t = %.3f: x = %s, xdot = %s, y = %s", t[i], fmt(x[i]), fmt(xdot[i]), fmt(y[i])))
      end
      -- Not vacuous: the spool did move to the commanded 1.5 % (eq. 10 settles in
      -- well under 1 s: 1e-6 covers the solver's tolerance on yv).
      local yv_end = col(run, "yv")[#t]
      assert(math.abs(math.abs(yv_end) - 0.015) <= 1e-6, "spool at " .. fmt(yv_end))
    end)
  end
end)

-- --- 7. ------------------------------------------------------------------------------

describe("section 4's story", function()
  -- Peak |xg| over [t0, t1] and its time.
  local function peak_abs_xg(run, t0, t1)
    local t, xg = col(run, "t"), col(run, "xg")
    local best, tb = -1, nil
    for i = 1, #t do
      if t[i] >= t0 and t[i] <= t1 and math.abs(xg[i]) > best then best, tb = math.abs(xg[i]), t[i] end
    end
    return best, tb
  end

  it("case 1: the acceleration peaks at the valve's opening and at its closing", function()
    local run = case1()
    local mid = 0.5 * (T_OPEN + T_CLOSE)
    local a1, t1 = peak_abs_xg(run, 0, mid)
    local a2, t2 = peak_abs_xg(run, mid, 1.0)
    -- 50 ms: the valve moves in a few tau (6.4 ms) and the load responds within
    -- about half a hydraulic period (~30 ms); the hold in between is smooth.
    assert(t1 >= T_OPEN and t1 <= T_OPEN + 0.05, "peak |xg| " .. fmt(a1) .. " g at t = " .. t1)
    assert(t2 >= T_CLOSE and t2 <= T_CLOSE + 0.05, "peak |xg| " .. fmt(a2) .. " g at t = " .. t2)
  end)

  it("case 1: the velocity is nearly constant while open, decreasing slightly", function()
    local run = case1()
    local v1, v2 = run:at(0.3, "xdot"), run:at(0.65, "xdot")
    assert(v2 < v1, "xdot(0.65) = " .. fmt(v2) .. " not below xdot(0.3) = " .. fmt(v1))
    -- 5 %: "fairly constant": over the hold the supply pressure falls ~4 %, and v
    -- follows the square root of the pressure drop across the metering edges.
    assert_rel(v1, v2, 0.05, "xdot(0.65) against xdot(0.3)")
  end)

  it("case 1: the accumulator pressure decreases monotonically while open", function()
    local run = case1()
    local t, y, pacc = col(run, "t"), col(run, "y"), col(run, "pacc")
    local n = 0
    for i = 2, #t do
      if y[i - 1] > 0 and y[i] > 0 then
        n = n + 1
        assert(pacc[i] < pacc[i - 1], "t = " .. t[i] .. ": pacc rose from " .. fmt(pacc[i - 1])
          .. " to " .. fmt(pacc[i]))
      end
    end
    assert(n > 400, "valve open for only " .. n .. " samples")
  end)

  it("cases 2 and 3: progressively smaller peak acceleration, similar peak velocity", function()
    local r1, r2, r3 = case1(), simulate(P, CASE2, 1.0), simulate(P, CASE3, 1.5)
    local a1, a2, a3 = peak_abs_xg(r1, 0, 1.0), peak_abs_xg(r2, 0, 1.0), peak_abs_xg(r3, 0, 1.5)
    assert(a2 < a1 and a3 < a2,
      "peak |xg|: case 1 " .. fmt(a1) .. ", case 2 " .. fmt(a2) .. ", case 3 " .. fmt(a3) .. " g")
    local v1 = r1:max("xdot")
    -- 5 %: the same 30 % hold; the ramps only reach it later, with the supply a
    -- little lower.
    assert_rel(v1, r2:max("xdot"), 0.05, "case 2 peak xdot against case 1")
    assert_rel(v1, r3:max("xdot"), 0.05, "case 3 peak xdot against case 1")
  end)
end)

-- --- 8. ------------------------------------------------------------------------------

describe("the listing variant (KQACT = 0.01, 2500 lb, TAU = 6 ms)", function()
  it("runs to the end, and with its leakage the load sinks after the valve closes", function()
    local pl = hyd.presets.tm101644 { variant = "listing" }
    assert(pl.actuator.leakage > 0, "the listing variant has no leakage")
    local run = simulate(pl, CASE1, 1.0)
    assert.equal("ok", run.status)
    assert.is_true(#run == 1001, "rows: " .. #run)
    -- Leakage across the piston, QL = KQACT (PCAP - PROD), lets the weight push
    -- oil from the cap side to the rod side: x falls once the valve is shut.
    local x1, x2 = run:at(0.75, "x"), run:at(1.0, "x")
    assert(x2 < x1, "x(1.0) = " .. fmt(x2) .. " not below x(0.75) = " .. fmt(x1))
  end)
end)

-- --- 9. ------------------------------------------------------------------------------

describe("ringing after the valve closes: the hydraulic natural frequency, eq. (25)", function()
  it("the period of xdot's oscillation matches 2 pi / W_N at the ringing position", function()
    local run = case1_long()
    local t, x, y, st = col(run, "t"), col(run, "x"), col(run, "y"), col(run, "stuck")
    local pcap, prod = col(run, "pcap"), col(run, "prod")
    local lim = P.limits
    -- The window: valve closed (y = 0, a closed volume on each side), after the
    -- last sample where a chamber pressure sat at its limit (the first swing
    -- cavitates the cap side at p_min), and before the piston sticks again.
    local i0 = index_at(run, T_CLOSE)
    while y[i0] ~= 0 do i0 = i0 + 1 end
    local i1 = i0
    while st[i1] == 0 do i1 = i1 + 1 end
    for i = i0, i1 do
      if pcap[i] <= lim.p_min or prod[i] <= lim.p_min or pcap[i] >= lim.p_max or prod[i] >= lim.p_max then
        i0 = i + 1
      end
    end
    local z = zero_crossings(run, t[i0], t[i1])
    assert(#z >= 5, "only " .. #z .. " zero crossings of xdot in " .. t[i0] .. ".." .. t[i1] .. " s")
    local period = 2 * (z[#z] - z[1]) / (#z - 1)
    -- Where it rings: the mean position over the window.
    local xs, n = 0, 0
    for i = i0, i1 do xs, n = xs + x[i], n + 1 end
    local xr = xs / n
    local vc, vr = ACAP * xr, AROD * (act.length - xr)         -- VCAP, VROD of the listing
    local wn = math.sqrt(P.fluid.bulk_modulus / MASS * (AROD ^ 2 / vr + ACAP ^ 2 / vc))   -- eq. (25)
    -- 10 %: eq. (25) is the linearised, frictionless system; the run has Coulomb
    -- friction (which shifts each half-swing's centre), viscous damping
    -- (xi = C/(2 W_N M) ~ 0.05, eq. 26), volumes that move with x, and the square-root
    -- orifice and pressure limits of the first swings.
    assert_rel(2 * math.pi / wn, period, 0.10,
      string.format("ringing period at x = %.3f in (W_N = %.1f rad/s)", xr, wn))
    for k = 3, #z do
      assert_rel(2 * math.pi / wn, z[k] - z[k - 2], 0.10,
        string.format("period from the crossings at %.4f and %.4f s", z[k - 2], z[k]))
    end
  end)
end)
