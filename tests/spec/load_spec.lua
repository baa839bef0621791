-- load_spec.lua: the load on the rod (src/model/load.c): the mounting angle and
-- the external force sys:simulate{ load_force = ... } (lbf, N in SI, + along +x).
--
-- Expected values are derived here from the force balance, eq. (9) of
-- TM-101644 with the load's terms (docs/MODEL.md section 9):
--   M xddot = PCAP ACAP - PROD AROD - KFV xdot - W sin(angle) + F(t) + FCF,
--   M = W / g whatever the angle, W = weight_piston + weight_load,
-- and INITIAL's chamber pressures balance the static load at t = 0.
local hyd = require "hyd"
local S = hyd.signal

local P = hyd.presets.tm101644()
local W = P.actuator.weight_piston + P.actuator.weight_load     -- 2050 lbf
local FSTK = P.actuator.stick_force

local CASE1 = 0.3 * (S.step(0.2) - S.step(0.7))

local function preset(edit)
  local p = hyd.presets.tm101644()
  if edit then edit(p) end
  return p
end

local function horizontal(p) p.actuator.angle_deg = 0 end

local function max_dx(a, b, col)
  local xa, xb = a:get(col or "x"), b:get(col or "x")
  assert.are.equal(#xa, #xb)
  local m = 0
  for i = 1, #xa do m = math.max(m, math.abs(xa[i] - xb[i])) end
  return m
end

describe("mounting angle and load_force", function()
  -- Vertical: -W sin(90) = -W. Horizontal: -W sin(0) = 0, and F = -W puts it
  -- back. The mass is W/g in both, and INITIAL balances -W + F = -W at t = 0 in
  -- both, so the two runs obey the same equations.
  for _, solver in ipairs { { method = "bdf" }, { method = "adams" }, { method = "rk4", dt = 1e-4 } } do
    it("vertical = horizontal + load_force = -W (" .. solver.method .. ")", function()
      local v = hyd.system(preset()):simulate{ command = CASE1, t_end = 1, solver = solver }
      local h = hyd.system(preset(horizontal)):simulate{ command = CASE1, t_end = 1, solver = solver,
        load_force = -W }
      assert.are.equal("ok", v.status)
      assert.are.equal("ok", h.status)
      local dx = max_dx(v, h)
      print(string.format("\n  %s: vertical vs horizontal + %g lbf: max |dx| = %.3g in", solver.method, -W, dx))
      assert.is_true(dx <= 1e-8)
      assert.is_true(max_dx(v, h, "pcap") <= 1e-6)
      -- the column shows the force given, the vertical run none
      assert.are.equal(-W, h:max("fload"))
      assert.are.equal(-W, h:min("fload"))
      assert.are.equal(0, v:max("fload"))
      -- and the run really moved: the equivalence is not of two resting pistons
      assert.is_true(v:max("x") > 9)
    end)
  end

  it("at 30 degrees gravity along the rod is W sin 30 = W/2: vertical = 30 deg + load_force -W/2", function()
    local v = hyd.system(preset()):simulate{ command = CASE1, t_end = 1 }
    local a = hyd.system(preset(function(p) p.actuator.angle_deg = 30 end)):simulate{
      command = CASE1, t_end = 1, load_force = -W / 2 }
    assert.is_true(max_dx(v, a) <= 1e-8)
    -- without the force the lighter load overshoots further (same mass, less weight)
    local b = hyd.system(preset(function(p) p.actuator.angle_deg = 30 end)):simulate{ command = CASE1, t_end = 1 }
    assert.is_true(b:max("x") > v:max("x") + 0.1)
  end)

  it("a signal load_force is a signal of the library: fload follows it, its breakpoints are stop times", function()
    local lf = -W + S.table{ { 0, 0 }, { 0.3, 0 }, { 0.5, 400 }, { 0.8, 400 } }
    local run = hyd.system(preset(horizontal)):simulate{ command = CASE1, t_end = 1, load_force = lf }
    local t, f = run:get("t"), run:get("fload")
    for i = 1, #t, 37 do
      assert.is.near(lf(t[i]), f[i], 1e-9)
    end
    -- a table knot is a stop: one more restart than with the constant force
    local c = hyd.system(preset(horizontal)):simulate{ command = CASE1, t_end = 1, load_force = -W }
    assert.is_true(run.stats.restarts >= c.stats.restarts + 2)
  end)

  it("a function load_force gives the run of the same signal, within the solver's tolerance", function()
    local h = hyd.system(preset(horizontal))
    local a = h:simulate{ command = CASE1, t_end = 1, load_force = -W }
    local b = h:simulate{ command = CASE1, t_end = 1, load_force = function() return -W end }
    assert.is_true(max_dx(a, b) <= 1e-4)
  end)

  it("INITIAL balances the initial load: a constant force leaves the closed-valve piston at rest", function()
    -- FTOTL(0) = 0 whatever the force, so the piston starts stuck and stays there
    for _, f in ipairs { 800, -800, 3000 } do
      local run = hyd.system(preset(function(p) p.actuator.x0 = 8 end)):simulate{
        command = 0, t_end = 0.2, load_force = f }
      assert.are.equal(8, run:max("x"))
      assert.are.equal(8, run:min("x"))
      assert.are.equal(1, run:min("stuck"))
      -- PCAP ACAP - PROD AROD = W - F and PCAP + PROD = POILCG (the split of IPCAP/IPROD)
      local d = hyd.system(preset()):derived()
      local pc, pr = run:get("pcap")[1], run:get("prod")[1]
      assert.is.near(W - f, pc * d.acap - pr * d.arod, 1e-9)
      assert.is.near(P.supply.pressure, pc + pr, 1e-9)
    end
  end)

  -- A stuck piston with the valve closed and no leakage: x and the chamber
  -- pressures cannot change, so FTOTL(t) = FTOTL(0) + F(t) - F(0) = F(t) - F(0)
  -- (INITIAL balanced F(0)). With F = F0 + r (t - t0) from t0 it reaches the
  -- sticking force, |FTOTL| = FSTK, at t_b = t0 + FSTK / |r|: there the FIA root
  -- fires and the piston breaks free, in the direction of the force.
  for _, r in ipairs { 500, -500, 2000 } do
    it(string.format("a stuck piston breaks free exactly when |F_net| reaches stick_force (ramp %g lbf/s)", r), function()
      local t0 = 0.1
      local tb = t0 + FSTK / math.abs(r)
      local sys = hyd.system(preset(function(p) p.actuator.x0 = 8 end))
      local lf = 100 + r * S.ramp(t0)
      local function at(t_end)
        return sys:simulate{ command = 0, t_end = t_end, output_dt = t_end / 4, load_force = lf }
      end
      -- just before t_b: still stuck, not moved, and the net force is the ramp's
      local before = at(tb - 1e-9)
      assert.are.equal(1, before:at(tb - 1e-9, "stuck"))
      assert.are.equal(8, before:max("x"))
      assert.are.equal(8, before:min("x"))
      assert.is.near(r * (tb - 1e-9 - t0), before:at(tb - 1e-9, "ftotl"), 1e-6)
      -- just after: free, friction FCF = -sign(F) FCOL, accelerating with the force
      local after = at(tb + 1e-9)
      assert.are.equal(0, after:at(tb + 1e-9, "stuck"))
      local sign = r > 0 and 1 or -1
      assert.is.near(-sign * P.actuator.coulomb, after:at(tb + 1e-9, "fcf"), 1e-9)
      assert.is_true(sign * after:at(tb + 1e-9, "xddot") > 0)
      -- where the run's stuck flag turns 0 (bisection on t_end): the root located
      local lo, hi = tb - 1e-3, tb + 1e-3
      for _ = 1, 50 do
        local mid = 0.5 * (lo + hi)
        if at(mid):at(mid, "stuck") == 1 then lo = mid else hi = mid end
      end
      print(string.format("\n  ramp %g lbf/s: break free predicted at t_b = %.12f s, found at %.12f s"
        .. " (error %.2g s)", r, tb, hi, hi - tb))
      assert.is_true(math.abs(hi - tb) <= 1e-12)
    end)
  end

  it("an SI system takes load_force in N and gives the in-lbf run", function()
    local IN, LBF = 0.0254, 4.4482216152605
    local a = hyd.system(preset(horizontal)):simulate{ command = CASE1, t_end = 1, load_force = -W }
    local si = hyd.system(hyd.units.params_to_si(preset(horizontal)))
    local b = si:simulate{ command = CASE1, t_end = 1, load_force = -W * LBF }
    local c = si:simulate{ command = CASE1, t_end = 1, load_force = function() return -W * LBF end }
    local xa, xb = a:get("x"), b:get("x")
    local m = 0
    for i = 1, #xa do m = math.max(m, math.abs(xa[i] * IN - xb[i])) end
    assert.is_true(m <= 1e-9 * IN)
    assert.is.near(-W * LBF, b:max("fload"), 1e-9 * W * LBF)
    assert.is.near(-W * LBF, c:max("fload"), 1e-9 * W * LBF)
  end)

  it("hyd.sweep takes load_force like sys:simulate (same rows)", function()
    local p = preset(horizontal)
    local lf = -W + 300 * S.ramp(0.3)
    local st = hyd.sweep{ params = p, vary = { ["actuator.viscous"] = { 40, 60 } }, command = CASE1,
      load_force = lf, t_end = 1, outputs = { xmax = "max:x", fmax = "max:fload" }, workers = 2,
      progress = false }
    for i, kv in ipairs { 40, 60 } do
      local q = preset(horizontal)
      q.actuator.viscous = kv
      local run = hyd.system(q):simulate{ command = CASE1, t_end = 1, load_force = lf }
      assert.are.equal(run:max("x"), st.rows[i].xmax)
      assert.are.equal(run:max("fload"), st.rows[i].fmax)
    end
  end)

  it("refuses a bad load_force by name", function()
    local sys = hyd.system(preset())
    for _, bad in ipairs { "100", {}, true } do
      local ok, err = pcall(sys.simulate, sys, { command = CASE1, t_end = 0.1, load_force = bad })
      assert.is_false(ok)
      assert.truthy(tostring(err):find("load_force: expected a signal, number or function, got " .. type(bad), 1, true), err)
    end
    local ok, err = pcall(sys.simulate, sys, { command = CASE1, t_end = 0.1, load_force = function() return "x" end })
    assert.is_false(ok)
    assert.truthy(tostring(err):find("load_force function returned string", 1, true), err)
    ok, err = pcall(sys.simulate, sys, { command = CASE1, t_end = 0.1, load_forc = 1 })
    assert.is_false(ok)
    assert.truthy(tostring(err):find("load_forc", 1, true), err)
  end)

  it("refuses a bad angle, rod_cap, spring rate or damping by name, value and rule", function()
    local cases = {
      { function(p) p.actuator.angle_deg = 120 end, "actuator.angle_deg = 120: expected a number in [-90, 90]" },
      { function(p) p.actuator.rod_cap = 2 end, "actuator.rod_cap = 2: expected less than actuator.bore = 2.0" },
      { function(p) p.load.spring_rate = -5 end, "load.spring_rate = -5: expected a finite number >= 0" },
      { function(p) p.load.damping = -1 end, "load.damping = -1: expected a finite number >= 0" },
    }
    for _, c in ipairs(cases) do
      local ok, err = pcall(hyd.system, preset(c[1]))
      assert.is_false(ok)
      assert.truthy(tostring(err):find(c[2], 1, true), err)
    end
  end)
end)
