-- supply_spec.lua: supply.kind (src/model/supply.c, docs/MODEL.md section 10).
--
-- An ideal source holds PACC = supply.pressure whatever it delivers. Behind it the
-- valve, held open at y = YV - DBAND, drives the piston at a steady velocity v that
-- the listing's equations give in closed form (derived here, section 4 of
-- docs/MODEL.md), with the chamber pressures steady (PDCAP = PDROD = 0):
--   cap:  QVC = y KQSER sqrt(PSRVP - PSRVB) = ACAP v,
--         PSRVP = PS - KQSUP (ACAP v)^2, PSRVB = PCAP + KQCAP (ACAP v)^2   eqs. (11), (19), (20)
--   rod:  -QVR = y KQSER sqrt(PSRVA - PSRVT) = AROD v,
--         PSRVA = PROD - KQROD (AROD v)^2, PSRVT = PRET + KQRET (AROD v)^2  eqs. (12), (21), (22)
--   force: XDDOT = 0 while moving up, FCF = -FCOL:
--         PCAP ACAP - PROD AROD - KFV v - FSTAT - FCOL = 0                  eq. (9)
-- so PCAP(v) and PROD(v) are explicit and v is the root of the force balance.
local hyd = require "hyd"
local S = hyd.signal

local function preset(kind)
  local p = hyd.presets.tm101644()
  p.supply.kind = kind
  return p
end

-- v from the equations above, by bisection (the balance falls with v).
local function steady_velocity(p, d, y)
  local ps, pr, pp = p.supply.pressure, p.supply.return_pressure, p.piping
  local kq = d.kqser
  local function balance(v)
    local qc, qr = d.acap * v, d.arod * v
    local pcap = ps - (pp.k_supply + pp.k_cap) * qc * qc - (qc / (y * kq)) ^ 2
    local prod = pr + (pp.k_return + pp.k_rod) * qr * qr + (qr / (y * kq)) ^ 2
    return pcap * d.acap - prod * d.arod - p.actuator.viscous * v - d.fstat - p.actuator.coulomb
  end
  local lo, hi = 0, 1000
  assert(balance(lo) > 0 and balance(hi) < 0)
  for _ = 1, 200 do
    local mid = 0.5 * (lo + hi)
    if balance(mid) > 0 then lo = mid else hi = mid end
  end
  return 0.5 * (lo + hi)
end

local CMD = 0.3 * S.step(0.2)   -- case 1's step, held open

describe("supply.kind", function()
  it("defaults to the accumulator: the preset without it runs as before", function()
    local p = hyd.presets.tm101644()
    local q = hyd.presets.tm101644(); q.supply.kind = nil
    local a = hyd.system(p):simulate{ command = CMD, t_end = 0.6 }
    local b = hyd.system(q):simulate{ command = CMD, t_end = 0.6 }
    assert.are.same(a:get("x"), b:get("x"))
    assert.are.same(a:get("pacc"), b:get("pacc"))
  end)

  it("ideal holds the supply pressure and the steady velocity the orifice equations give", function()
    local p = preset("ideal")
    local sys = hyd.system(p)
    local d = sys:derived()
    local r = sys:simulate{ command = CMD, t_end = 1.0, output_dt = 1e-3 }
    local t, x, xdot, pacc = r:get("t"), r:get("x"), r:get("xdot"), r:get("pacc")
    for i = 1, #t do assert.are.equal(p.supply.pressure, pacc[i]) end
    local v = steady_velocity(p, d, 0.3 - p.valve.deadband)
    -- from 0.45 s (the start transient gone) until x nears the upper stop
    local n, worst = 0, 0
    for i = 1, #t do
      if t[i] >= 0.45 and x[i] < p.actuator.stroke_max - 0.5 then
        n = n + 1
        worst = math.max(worst, math.abs(xdot[i] - v) / v)
      end
    end
    assert.is_true(n > 200)
    assert.is_true(worst < 1e-4, string.format("steady %.6f in/s, worst rel. error %.3g", v, worst))
    -- the accumulator's run is slower: its pressure falls as it delivers
    local acc = hyd.system(preset("accumulator")):simulate{ command = CMD, t_end = 1.0, output_dt = 1e-3 }
    assert.is_true(acc:min("pacc") < p.supply.pressure - 100)
    assert.is_true(acc:at(0.9, "xdot") < v * 0.99)
  end)

  it("is refused by name when it is not a kind", function()
    require("helpers").raises('supply.kind = "idael": expected "accumulator"', hyd.system, preset("idael"))
  end)

  it("ideal still counts the oil it delivers: DELVOL = ACAP (X - X0) before the stop", function()
    -- QSUP = QCAP = ACAP XDOT while extending (interpretation 3), DELVOL = INTEG(QSUP)
    local sys = hyd.system(preset("ideal"))
    local d = sys:derived()
    local r = sys:simulate{ command = CMD, t_end = 0.9 }
    local dv, want = r:at(0.9, "delvol"), d.acap * (r:at(0.9, "x") - d.x0)
    assert.is_true(want > 30)
    assert.is.near(want, dv, 1e-4 * want)
    assert.are.equal(3000, r:min("pacc"))
  end)
end)
