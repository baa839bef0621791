-- pump_spec.lua: supply.kind = "pump" (src/model/pump.c, docs/MODEL.md section 10):
-- a fixed-displacement pump and a relief valve on a pressure-line node.
--
-- Derived here from the node's continuity, (V/B) dP/dt = QP - QR - QSUP, with
-- QR = QP (P - PC)/(PF - PC) past crack (0 below), QSUP the valve's draw:
--   valve shut (QSUP = 0), from P0 < PC: P rises linearly, P0 + QP B t / V, until
--   crack at tc = (PC - P0) V / (B QP); then P -> PC + QP grad (grad = (PF - PC)/QP,
--   i.e. PF) with the time constant V (PF - PC) / (B QP).
--   At every sample: QP t = INT QR dt + DELVOL + (V/B)(P - P0) (DELVOL = INT QSUP).
local hyd = require "hyd"
local S = hyd.signal

local function pump_preset(edit)
  local p = hyd.presets.tm101644()
  p.supply.kind = "pump"
  if edit then edit(p) end
  return p
end

-- hyd.system(p) refuses p with a message containing text
local function refused(p, text) require("helpers").raises(text, hyd.system, p) end

describe("supply.kind = \"pump\"", function()
  -- The relief by its full-flow pressure PF (gradient (PF - PC)/QP) or by its
  -- gradient G itself (relief.gradient, psi per in^3/s): crack + QP G either way.
  for _, form in ipairs { "full_flow_pressure", "gradient" } do
  it("valve shut: rises at QP B / V, cracks at tc, settles at crack + Q gradient (relief." .. form .. ")", function()
    local G = 5.0                                   -- psi per in^3/s: 231 psi over 46.2 in^3/s
    local p = pump_preset(function(q)
      q.supply.pressure = 2800
      if form == "gradient" then q.relief.full_flow_pressure, q.relief.gradient = nil, G end
    end)
    local sys = hyd.system(p)
    local B, V = p.fluid.bulk_modulus, p.pump.node_volume
    local QP = p.pump.flow * p.constants.in3s_per_gpm
    local PC = p.relief.crack_pressure
    local grad = form == "gradient" and G or (p.relief.full_flow_pressure - PC) / QP
    local final = PC + QP * grad                     -- crack + Q gradient
    local tc = (PC - 2800) * V / (B * QP)
    local tau = V * grad / B                         -- V (PF - PC) / (B QP)
    local r = sys:simulate{ command = 0, t_end = 30 * tau, output_dt = tc / 50, solver = { rtol = 1e-9 } }
    assert.are.equal("ok", r.status)
    assert.are.equal(1, r.stats.events)          -- the relief cracking, nothing else
    local t, pn, qr = r:get("t"), r:get("pnode"), r:get("qrelief")
    local worst_rise, worst_exp = 0, 0
    for i = 1, #t do
      assert.are.equal(QP, r:get("qpump")[i])
      if t[i] < tc * (1 - 1e-9) then
        worst_rise = math.max(worst_rise, math.abs(pn[i] - (2800 + QP * B * t[i] / V)))
        assert.are.equal(0, qr[i])
      elseif t[i] > tc * (1 + 1e-9) then
        local want = final - (final - PC) * math.exp(-(t[i] - tc) / tau)
        worst_exp = math.max(worst_exp, math.abs(pn[i] - want))
      end
    end
    print(string.format("pump_spec (%s): crack at %.6g s, tau %.6g s; end %.6f psig vs crack + Q grad %.6f"
      .. " (rel %.2g); rise off by %.2g psi, approach by %.2g psi", form, tc, tau, pn[#pn], final,
      math.abs(pn[#pn] - final) / final, worst_rise, worst_exp))
    assert.is_true(math.abs(pn[#pn] - final) <= 0.01 * final)
    assert.is_true(math.abs(pn[#pn] - final) <= 1e-3)   -- and far closer than the 1 %
    assert.is_true(worst_rise < 1e-3)
    assert.is_true(worst_exp < 1e-3)
    -- trim puts the shut valve's node there too
    assert.is.near(final, sys:trim{ x = 8.0 }.pnode, 1e-9 * final)
  end)
  end

  it("displacement x speed gives the same pump as its flow", function()
    local p = pump_preset(function(q)
      q.pump.flow, q.pump.displacement, q.pump.speed_rpm = 0, 0.5, 1386   -- 11.55 in^3/s = 3 gpm
    end)
    local r = hyd.system(p):simulate{ command = 0, t_end = 0.05 }
    assert.is.near(0.5 * 1386 / 60, r:get("qpump")[1], 1e-12)
    assert.is.near(3.0, r:get("qpumpg")[1], 1e-12)
  end)

  -- The valve's source flow QSUP is the actuator's (the listing's piston flow) for
  -- the paper's overlapped valve; an underlapped valve (valve.lap, the four-edge
  -- valve) also leaks through its open null (its own metered flows), and here the
  -- relief is given by its gradient: QP t = INT QR + INT QSUP + (V/B)(P - P0) holds
  -- at every sample for both.
  for _, form in ipairs { "deadband", "underlap" } do
  it("balances the flows at every sample through a step: pump = relief + actuator + leakage + compressibility ("
      .. form .. ")", function()
    local p = pump_preset(function(q)
      if form == "underlap" then
        q.valve.deadband, q.valve.lap = nil, { pa = -0.01, pb = -0.01, at = -0.01, bt = -0.01 }
        q.relief.full_flow_pressure, q.relief.gradient = nil, 200 / (12 * 3.85)
      end
    end)
    local B, V = p.fluid.bulk_modulus, p.pump.node_volume
    local r = hyd.system(p):simulate{ command = 0.3 * (S.step(0.2) - S.step(0.5)), t_end = 1.0,
      output_dt = 2e-5 }
    assert.are.equal("ok", r.status)
    local t, qp, qr, dv, pn = r:get("t"), r:get("qpump"), r:get("qrelief"), r:get("delvol"), r:get("pnode")
    local qs = r:get("qsup")
    local relief_vol, sup_vol, worst, worst_sup, pumped = 0, 0, 0, 0, 0
    for i = 2, #t do
      local h = t[i] - t[i - 1]
      relief_vol = relief_vol + 0.5 * h * (qr[i] + qr[i - 1])      -- trapezoid
      sup_vol = sup_vol + 0.5 * h * (qs[i] + qs[i - 1])
      pumped = qp[i] * t[i]
      local stored = V / B * (pn[i] - pn[1])
      worst = math.max(worst, math.abs(pumped - (relief_vol + dv[i] + stored)))
      worst_sup = math.max(worst_sup, math.abs(pumped - (relief_vol + sup_vol + stored)))
    end
    local n = #t
    print(string.format("pump_spec (%s): flow balance over %d samples: pumped %.4f in^3, worst imbalance %.3g in^3"
      .. " (%.3g with INT QSUP); at the end QP %.4f = QR %.4f + QSUP %.4f in^3/s", form,
      n, pumped, worst, worst_sup, qp[n], qr[n], qs[n]))
    assert.is_true(r:min("pnode") < p.relief.crack_pressure - 100)   -- the step draws it down
    assert.is_true(r:max("qrelief") > 0.9 * qp[1])                   -- and the relief takes it all after
    assert.is_true(worst < 1e-4 * pumped)
    assert.is_true(worst_sup < 1e-4 * pumped)
    if form == "underlap" then
      assert.is_true(qs[n] > 0.1)                  -- the null leakage keeps drawing from the node
    else
      assert.are.equal(0, qs[n])                   -- the overlapped valve shut: nothing
    end
  end)
  end

  it("adds the node pressure to the states: trim and linearize see it", function()
    local sys = hyd.system(pump_preset())
    local lin = sys:linearize{ x = 8.0 }
    assert.are.same({ "yv", "x", "xdot", "pcap", "prod", "delvol", "pnode" }, lin.states)
    local tr = sys:trim{ x = 8.0 }
    assert.are.equal(3200, tr.pnode)                     -- shut valve: the relief's full-flow point
    -- node pole: -B QP / (V (PF - PC)), the relief's slope against the node's capacitance
    local p = pump_preset()
    local want = -p.fluid.bulk_modulus * p.pump.flow * p.constants.in3s_per_gpm
      / (p.pump.node_volume * (p.relief.full_flow_pressure - p.relief.crack_pressure))
    local found
    for _, pl in ipairs(lin.poles) do
      if math.abs(pl.im) == 0 and math.abs(pl.re - want) < 1e-6 * math.abs(want) then found = true end
    end
    assert.is_true(found)
    local both = hyd.system(pump_preset(function(q)
      q.valve.order, q.valve.wn_hz, q.valve.zeta = 2, 60, 0.5 end)):linearize{ x = 8.0 }
    assert.are.same({ "yv", "x", "xdot", "pcap", "prod", "delvol", "yvdot", "pnode" }, both.states)
  end)

  it("is refused by name: full flow below crack, crack below return, no delivery", function()
    refused(pump_preset(function(q) q.relief.full_flow_pressure = 2900 end),
      "relief.full_flow_pressure = 2900: expected greater than relief.crack_pressure = 3000")
    refused(pump_preset(function(q) q.relief.crack_pressure = 20 end),
      "relief.crack_pressure = 20: expected greater than supply.return_pressure = 25")
    refused(pump_preset(function(q) q.pump.flow = 0 end), "pump.displacement = 0")
    refused(pump_preset(function(q) q.pump.flow, q.pump.displacement = 0, 1 end), "pump.speed_rpm = 0")
    -- the gradient: positive, and in place of full_flow_pressure, not beside it
    refused(pump_preset(function(q) q.relief.full_flow_pressure, q.relief.gradient = nil, 0 end),
      "relief.gradient = 0: expected a finite number > 0")
    refused(pump_preset(function(q) q.relief.full_flow_pressure, q.relief.gradient = nil, -2 end),
      "relief.gradient = -2: expected a finite number > 0")
    refused(pump_preset(function(q) q.relief.gradient = 5 end),
      "relief.gradient = 5, relief.full_flow_pressure = 3200.0: expected exactly one of them")
    refused(pump_preset(function(q) q.relief.full_flow_pressure = nil end),
      "relief.gradient = nil, relief.full_flow_pressure = nil: expected exactly one of them")
    -- hyd.merge gives one and drops the other
    assert.is_nil(hyd.merge(pump_preset(), { relief = { gradient = 5 } }).relief.full_flow_pressure)
    -- the same full-flow value is fine for the other supplies, which do not use it
    local p = hyd.presets.tm101644(); p.relief.full_flow_pressure = 2900
    assert.is_truthy(hyd.system(p))
  end)

describe("pump.accumulator = \"node\"", function()
  -- The gas shares the node's pressure: (V/B + VOLN2/(GAMM (P + ATM))) dP/dt =
  -- QP - QR - QSUP, VOLN2 = (KACCM/(P + ATM))^(1/GAMM) (eq. 14). From P0 to crack
  -- the pump fills the node's oil compressibility and the gas it compresses:
  --   QP tc = (V/B)(PC - P0) + VOLN2(P0) - VOLN2(PC).
  local function with_acc(edit)
    return pump_preset(function(q)
      q.pump.accumulator = "node"
      q.supply.pressure = 2800
      if edit then edit(q) end
    end)
  end

  it("cracks when the gas is compressed to crack and settles at the full-flow pressure", function()
    local p = with_acc()
    local sys = hyd.system(p)
    local d = sys:derived()
    local B, V, g, atm = p.fluid.bulk_modulus, p.pump.node_volume, p.accumulator.gamma, p.constants.atm
    local QP = p.pump.flow * p.constants.in3s_per_gpm
    local PC, PF = p.relief.crack_pressure, p.relief.full_flow_pressure
    local function vgas(P) return (d.kaccm / (P + atm)) ^ (1 / g) end
    local tc = (V / B * (PC - 2800) + vgas(2800) - vgas(PC)) / QP
    local dt = tc / 401.3   -- no sample at tc itself
    local r = sys:simulate{ command = 0, t_end = 30, output_dt = dt, solver = { rtol = 1e-9 } }
    assert.are.equal("ok", r.status)
    local t, qr = r:get("t"), r:get("qrelief")
    local first
    for i = 1, #t do if qr[i] > 0 then first = t[i]; break end end
    print(string.format("pump_spec: accumulator on the node cracks at %.6f s (derived %.6f s), ends at %.4f psig",
      first, tc, r:get("pnode")[#t]))
    assert.is_true(first > tc * (1 - 1e-6) and first - dt < tc * (1 + 1e-6))
    -- before crack every sample lies on QP t = (V/B)(P - P0) + VOLN2(P0) - VOLN2(P)
    local pn, worst = r:get("pnode"), 0
    for i = 1, #t do
      if t[i] < tc then
        worst = math.max(worst, math.abs(QP * t[i] - (V / B * (pn[i] - 2800) + vgas(2800) - vgas(pn[i]))))
      end
    end
    print(string.format("pump_spec: rise to crack off the isentrope by %.3g in^3 (of %.4g)", worst, QP * tc))
    assert.is_true(worst < 1e-6 * QP * tc)
    assert.is.near(PF, r:get("pnode")[#t], 0.01 * PF)
    assert.are.same(r:get("pnode"), r:get("pacc"))       -- one pressure for gas and node
    local lin = sys:linearize{ x = 8.0 }                 -- DELVOL holds the node: no pnode
    assert.are.same({ "yv", "x", "xdot", "pcap", "prod", "delvol" }, lin.states)
  end)

  it("balances: pump = relief + actuator + node compressibility - accumulator's oil, every sample", function()
    local p = with_acc(function(q) q.supply.pressure = 3000 end)
    local B, V = p.fluid.bulk_modulus, p.pump.node_volume
    local r = hyd.system(p):simulate{ command = 0.3 * (S.step(0.2) - S.step(0.5)), t_end = 1.0,
      output_dt = 2e-5 }
    assert.are.equal("ok", r.status)
    local t, qp, qr, qs, dv, pn = r:get("t"), r:get("qpump"), r:get("qrelief"), r:get("qsup"),
      r:get("delvol"), r:get("pnode")
    local vr, vs, worst = 0, 0, 0
    for i = 2, #t do
      local h = t[i] - t[i - 1]
      vr = vr + 0.5 * h * (qr[i] + qr[i - 1])
      vs = vs + 0.5 * h * (qs[i] + qs[i - 1])
      worst = math.max(worst, math.abs(qp[i] * t[i] - (vr + vs + V / B * (pn[i] - pn[1]) - dv[i])))
    end
    print(string.format("pump_spec: with the accumulator, worst imbalance %.3g in^3 of %.4f pumped",
      worst, qp[1] * t[#t]))
    assert.is_true(r:max("delvol") - r:min("delvol") > 1)   -- the gas took and gave oil
    assert.is_true(worst < 1e-4 * qp[1] * t[#t])
  end)
end)
end)

describe("pump.compensator_pressure", function()
  -- Displacement PDISP follows the compensator's target in first order:
  --   tau dPDISP/dt = target(P) - PDISP, target = 1 below PC - band, (PC - P)/band
  --   in the band, 0 above PC; the pump delivers PDISP QP.
  -- Valve shut and no relief flow, in the band, the node (V/B) dP/dt = PDISP QP
  -- with x = PC - P gives x'' + x'/tau + QP B/(V band tau) x = 0: the
  -- linearisation's pole pair, and the rest point P = PC, PDISP = 0.
  local function compensated(edit)
    return pump_preset(function(q)
      q.pump.compensator_pressure, q.pump.compensator_band, q.pump.compensator_tau = 2900, 200, 0.01
      if edit then edit(q) end
    end)
  end

  it("linearises at rest (P = PC, PDISP = 0) to the pole pair of node and displacement", function()
    local p = compensated()
    local sys = hyd.system(p)
    local tr = sys:trim{ x = 8.0 }
    assert.are.equal(2900, tr.pnode)
    assert.are.equal(0, tr.pdisp)
    local lin = sys:linearize{ x = 8.0 }
    assert.are.same({ "yv", "x", "xdot", "pcap", "prod", "delvol", "pnode", "pdisp" }, lin.states)
    local tau, band = 0.01, 200
    local k = p.pump.flow * p.constants.in3s_per_gpm * p.fluid.bulk_modulus / p.pump.node_volume
    local re, im = -1 / (2 * tau), math.sqrt(k / (band * tau) - 1 / (4 * tau ^ 2))
    local found, got = 0, nil
    for _, pl in ipairs(lin.poles) do
      if math.abs(pl.re - re) < 1e-6 * im and math.abs(math.abs(pl.im) - im) < 1e-6 * im then
        found, got = found + 1, pl
      end
    end
    print(string.format("pump_spec: compensator pole pair %.6f +- %.6f i (derived %.6f +- %.6f i)",
      got and got.re or 0 / 0, got and math.abs(got.im) or 0 / 0, re, im))
    assert.are.equal(2, found)
  end)

  it("with the accumulator on the node, the shut valve settles at the compensator pressure", function()
    local p = compensated(function(q) q.pump.accumulator, q.supply.pressure = "node", 2500 end)
    local r = hyd.system(p):simulate{ command = 0, t_end = 40, output_dt = 0.05 }
    assert.are.equal("ok", r.status)
    local pn = r:get("pnode")
    print(string.format("pump_spec: compensated pump ends at %.7f psig (setting 2900), pdisp %.3g",
      pn[#pn], r:get("pdisp")[#pn]))
    assert.is.near(2900, pn[#pn], 1e-3)
    assert.are.equal(0, r:max("qrelief"))                  -- never reached crack
    assert.is_true(r:get("pdisp")[#pn] < 1e-9)
    assert.are.equal(1, r:get("pdisp")[1])                 -- full below PC - band
  end)

  it("is refused by name without its band or time constant", function()
    refused(compensated(function(q) q.pump.compensator_band = 0 end), "pump.compensator_band = 0")
    refused(compensated(function(q) q.pump.compensator_tau = 0 end), "pump.compensator_tau = 0")
  end)
end)
