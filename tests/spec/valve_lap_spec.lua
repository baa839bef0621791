-- valve_lap_spec.lua: valve.lap per metering edge and valve.flow_curve
-- (src/model/valve.c, the four-edge valve in model.c; docs/MODEL.md section 10).
--
-- Derived here. Edges P->A, P->B, A->T, B->T (A = cap port, B = rod port), edge e
-- open by o = +-yv - lap_e, passing Q = g(o) KQSER sqrt(dp) (eq. 11), g(o) = o, or
-- the flow curve's fraction. With every edge underlapped by u (lap = -u) and the
-- spool at y, a blocked chamber (piston held) settles where its supply and return
-- edges pass the same flow: (u + y)^2 (PS - PA) = (u - y)^2 (PA - PT), so
--   PA = PT + (PS - PT) (u + y)^2 / ((u + y)^2 + (u - y)^2),  PB the same with -y,
-- and at null (y = 0) PA = PB = (PS + PT)/2 with the null leakage through both
-- sides   QL0 = 2 g(u) KQSER sqrt((PS - PT)/2),
-- and a finite null pressure gain d(PA - PB)/dy = 2 (PS - PT)/u (overlapped: none,
-- the chambers are sealed). Free to move, a double-rod piston (areas A) with
-- viscous damping KFV linearises at null to the flow gain Kq = 2 KQSER sqrt(dP),
-- flow-pressure coefficient Kc = KQSER u / sqrt(dP) (dP = (PS - PT)/2) per chamber:
--   Kq y - Kc dPA = A v,  -Kq y - Kc dPB = -A v,  A (dPA - dPB) = KFV v
--   => v / y = 2 A Kq / (KFV Kc + 2 A^2)          (the velocity gain at rest)
local hyd = require "hyd"
local S = hyd.signal

local function raises(text, f, ...) require("helpers").raises(text, f, ...) end

-- The paper's valve with every edge lapped by lap[e] (valve.deadband dropped).
local function lapped(lap, edit)
  local p = hyd.merge(hyd.presets.tm101644(), { valve = { lap = lap } })
  if edit then edit(p) end
  return p
end

-- A horizontal double-rod cylinder on an ideal source: no static load, equal areas.
local function bench(p)
  p.supply.kind = "ideal"
  p.actuator.angle_deg = 0
  p.actuator.rod_cap = p.actuator.rod
  p.actuator.x0 = 8.5
  return p
end

local function under(u) return { pa = -u, pb = -u, at = -u, bt = -u } end

describe("valve.lap", function()
  it("with one overlap on every edge is the deadband: the paper's runs, bit for bit", function()
    local case = hyd.presets.tm101644_cases()[1]
    for _, variant in ipairs { "table1", "listing" } do
      local p = hyd.presets.tm101644 { variant = variant }
      local q = hyd.merge(p, { valve = { lap = { pa = 0.02, pb = 0.02, at = 0.02, bt = 0.02 } } })
      assert.is_nil(q.valve.deadband)
      local a = hyd.system(p):simulate{ command = case.command, t_end = case.t_end }
      local b = hyd.system(q):simulate{ command = case.command, t_end = case.t_end }
      for _, c in ipairs(a:columns()) do assert.are.same(a:get(c), b:get(c), c) end
      assert.are.same(a.stats, b.stats)
    end
  end)

  it("with unequal overlaps meters by the four edges: case 1 as the deadband's within its compressibility", function()
    -- +y opens P->A and B->T (lap 0.02 as the deadband), -y never opens P->B or A->T
    -- in case 1: the four-edge valve, whose source flow is the valve's own (QSUP =
    -- Q_PA) where the listing takes the piston's (ACAP XDOT): the two differ by the
    -- cap chamber's compressibility only
    local case = hyd.presets.tm101644_cases()[1]
    local a = hyd.system(hyd.presets.tm101644()):simulate{ command = case.command, t_end = case.t_end }
    local b = hyd.system(lapped { pa = 0.02, bt = 0.02, pb = 0.03, at = 0.03 })
      :simulate{ command = case.command, t_end = case.t_end }
    assert.are.equal("ok", b.status)
    local dx = 0
    for i, x in ipairs(a:get("x")) do dx = math.max(dx, math.abs(x - b:get("x")[i])) end
    print(string.format("valve_lap_spec: case 1, four edges vs deadband: max |dx| %.3g in, x max %.5f vs %.5f",
      dx, b:max("x"), a:max("x")))
    assert.is_true(dx < 2e-3)
    assert.is_true(dx > 0)                     -- a different path, not the same one
  end)

  for _, form in ipairs { "linear", "flow_curve" } do
    it("underlapped: null leakage 2 g(u) KQSER sqrt((PS - PT)/2) and the blocked pressures of the orifice law (" .. form .. ")", function()
      local u = 0.01
      local p = bench(lapped(under(u)))
      p.actuator.stick_force = 1e6             -- held: the chambers are blocked
      -- a curve whose fraction at u is half the opening: half the leakage
      local g = u
      if form == "flow_curve" then
        p.valve.flow_curve = { { 0, 0 }, { u, u / 2 }, { 0.5, 0.4 }, { 1, 1 } }
        g = u / 2
      end
      local sys = hyd.system(p)
      local kq = sys:derived().kqser
      local ps, pt = p.supply.pressure, p.supply.return_pressure
      local r = sys:simulate{ command = 0, t_end = 5, solver = { rtol = 1e-10 } }
      assert.are.equal("ok", r.status)
      local n = #r:get("t")
      local leak = 2 * g * kq * math.sqrt((ps - pt) / 2)
      local mid = (ps + pt) / 2
      print(string.format("valve_lap_spec (%s): null leakage %.9f in^3/s (derived %.9f), pcap %.6f prod %.6f (mid %.6f)",
        form, r:get("qsup")[n], leak, r:get("pcap")[n], r:get("prod")[n], mid))
      assert.is.near(leak, r:get("qsup")[n], 1e-7 * leak)
      assert.is.near(leak, r:get("qret")[n], 1e-7 * leak)
      assert.is.near(mid, r:get("pcap")[n], 1e-6)
      assert.is.near(mid, r:get("prod")[n], 1e-6)
      assert.are.equal(8.5, r:get("x")[n])
      -- the overlapped deadband passes nothing at null
      local shut = hyd.system(bench(hyd.presets.tm101644())):simulate{ command = 0, t_end = 0.5 }
      assert.are.equal(0, shut:max("qsup"))
      if form == "linear" then
        -- off null, y = 4e-3 and 1e-4: the blocked pressures, a finite null pressure gain
        for _, y in ipairs { 4e-3, 1e-4 } do
          local ry = sys:simulate{ command = y, t_end = 5, solver = { rtol = 1e-10 } }
          local m = #ry:get("t")
          local function rest(s) return pt + (ps - pt) * (u + s) ^ 2 / ((u + s) ^ 2 + (u - s) ^ 2) end
          assert.is.near(rest(y), ry:get("pcap")[m], 1e-6)
          assert.is.near(rest(-y), ry:get("prod")[m], 1e-6)
          local gain = (ry:get("pcap")[m] - ry:get("prod")[m]) / y
          print(string.format("valve_lap_spec: y = %g: pcap - prod = %.6f psi, %.6g psi per unit (null gain 2 (PS - PT)/u = %.6g)",
            y, ry:get("pcap")[m] - ry:get("prod")[m], gain, 2 * (ps - pt) / u))
          if y < 1e-3 then assert.is.near(2 * (ps - pt) / u, gain, 1e-3 * gain) end
        end
      end
    end)
  end

  it("underlapped: a velocity gain at rest, 2 A Kq / (KFV Kc + 2 A^2); overlapped none", function()
    local u = 0.01
    local p = bench(lapped(under(u)))
    local sys = hyd.system(p)
    local d = sys:derived()
    local dP = (p.supply.pressure - p.supply.return_pressure) / 2
    local kq, kc = 2 * d.kqser * math.sqrt(dP), d.kqser * u / math.sqrt(dP)
    local a = d.acap
    local want = 2 * a * kq / (p.actuator.viscous * kc + 2 * a * a)
    local lin = sys:linearize{ x = 8.5, ycmd = 0 }
    print(string.format("valve_lap_spec: velocity gain at null %.6f in/s per unit (derived %.6f)", lin.velocity_gain, want))
    assert.is.near(want, lin.velocity_gain, 1e-5 * want)
    assert.are.equal(d.acap, d.arod)
    -- the trim holds both chambers at the mid pressure
    local tr = sys:trim{ x = 8.5, ycmd = 0 }
    assert.is.near(p.supply.pressure - dP, tr.pcap, 1e-9)
    assert.is.near(p.supply.pressure - dP, tr.prod, 1e-9)
    -- the paper's overlapped valve: no flow gain at null
    assert.are.equal(0, hyd.system(bench(hyd.presets.tm101644())):linearize{ x = 8.5, ycmd = 0 }.velocity_gain)
    -- a second-order spool on it: its pole pair -zeta wn +- i wn sqrt(1 - zeta^2) as well
    p.valve.order, p.valve.wn_hz, p.valve.zeta = 2, 80, 0.4
    local l2 = hyd.system(p):linearize{ x = 8.5, ycmd = 0 }
    local wn = 2 * math.pi * 80
    local found
    for _, m in ipairs(l2.modes) do
      if math.abs(m.wn - wn) < 1e-6 * wn and math.abs(m.zeta - 0.4) < 1e-6 then found = true end
    end
    assert.is_true(found)
    assert.is.near(want, l2.velocity_gain, 1e-5 * want)
  end)

  it("trim refuses a rest the open edges cannot hold", function()
    -- the paper's vertical load on mid pressures: 2246 lbf up against 2050 down
    raises("the piston cannot be at rest there, so there is no equilibrium",
      function() return hyd.system(lapped(under(0.01))):trim{ x = 8.5, ycmd = 0 } end)
  end)

  it("refuses bad laps by name", function()
    raises("valve.lap.pa = 1: expected a number in (-1, 1)", hyd.system, lapped { pa = 1, pb = 0, at = 0, bt = 0 })
    raises("valve.lap.bt = -1.5: expected a number in (-1, 1)", hyd.system, lapped { pa = 0, pb = 0, at = 0, bt = -1.5 })
    raises("valve.lap.at = nan: expected a number in (-1, 1)", hyd.system, lapped { pa = 0, pb = 0, at = 0 / 0, bt = 0 })
    raises("valve.lap.bt = nil: expected a number", hyd.system, lapped { pa = 0, pb = 0, at = 0 })
    raises("valve.lap.pc = 0: expected only the edges pa, pb, at, bt", hyd.system,
      lapped { pa = 0, pb = 0, at = 0, bt = 0, pc = 0 })
    raises("valve.lap = 0.02: expected a table { pa =, pb =, at =, bt = }", hyd.system, lapped(0.02))
    local p = hyd.presets.tm101644(); p.valve.lap = under(0.01)
    raises("valve.lap = table", hyd.system, p)
    raises("expected exactly one of them", hyd.system, p)
    p.valve.order = 3
    p.valve.lap = nil
    raises("valve.order = 3: expected 1 or 2", hyd.system, p)
  end)

  it("is no continuous parameter: sys:sensitivity and an FMU refuse it rather than lose it", function()
    local p = lapped(under(0.01))
    raises("valve.lap\" not a continuous parameter", function()
      return hyd.system(p):sensitivity{ command = 0.3, params = { "valve.lap" }, t_end = 0.1 } end)
    raises("valve.lap is a table, which an FMU does not carry yet", hyd.fmu.export, p, "never_written.fmu")
    raises("parameter 'valve.lap': a table", hyd.fmu.export, hyd.presets.tm101644(), "never_written.fmu",
      { parameters = { "valve.lap" } })
  end)
end)

describe("valve.flow_curve", function()
  local CMD = 0.3 * S.step(0.2)   -- held open: opening y = 0.28 past the deadband

  local function curve(c)
    local p = hyd.presets.tm101644()
    p.supply.kind = "ideal"
    p.valve.flow_curve = c
    return p
  end

  it("{ {0, 0}, {1, 1} } is the linear valve, bit for bit", function()
    local a = hyd.system(curve(nil)):simulate{ command = CMD, t_end = 0.6 }
    local b = hyd.system(curve { { 0, 0 }, { 1, 1 } }):simulate{ command = CMD, t_end = 0.6 }
    for _, c in ipairs(a:columns()) do assert.are.same(a:get(c), b:get(c), c) end
  end)

  it("scales the flow: opening 0.28 at fraction 0.15 moves as the linear valve at opening 0.15", function()
    local a = hyd.system(curve { { 0, 0 }, { 0.1, 0.03 }, { 0.28, 0.15 }, { 0.6, 0.5 }, { 1, 1 } })
      :simulate{ command = CMD, t_end = 1.5, solver = { rtol = 1e-10 } }
    local b = hyd.system(curve(nil)):simulate{ command = (0.02 + 0.15) * S.step(0.2), t_end = 1.5,
      solver = { rtol = 1e-10 } }
    -- both at the same steady velocity (the orifice law with y -> 0.15) once settled
    local va, vb = a:at(1.2, "xdot"), b:at(1.2, "xdot")
    print(string.format("valve_lap_spec: steady velocity with the curve %.9f in/s, linear at the curve's fraction %.9f",
      va, vb))
    assert.is.near(vb, va, 1e-8 * vb)
    -- and slower than the linear valve at the same command
    local c = hyd.system(curve(nil)):simulate{ command = CMD, t_end = 0.6 }
    assert.is_true(c:at(0.5, "xdot") > 1.5 * va)
  end)

  it("refuses a curve that is not monotonic, by name", function()
    raises("valve.flow_curve[3][2] = 0.2: expected at least valve.flow_curve[2][2] = 0.3 (a monotonic curve",
      hyd.system, curve { { 0, 0 }, { 0.4, 0.3 }, { 0.6, 0.2 }, { 1, 1 } })
    raises("valve.flow_curve[3][1] = 0.4: expected greater than valve.flow_curve[2][1] = 0.5",
      hyd.system, curve { { 0, 0 }, { 0.5, 0.3 }, { 0.4, 0.4 }, { 1, 1 } })
    raises("valve.flow_curve[1][2] = 0.1: expected 0", hyd.system, curve { { 0, 0.1 }, { 1, 1 } })
    raises("valve.flow_curve[2][2] = 0: expected > 0", hyd.system, curve { { 0, 0 }, { 1, 0 } })
    raises("valve.flow_curve[2] = ", hyd.system, curve { { 0, 0 }, { 1 } })
    raises("valve.flow_curve = ", hyd.system, curve { { 0, 0 } })
  end)
end)
