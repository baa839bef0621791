-- sensitivity_closed_spec.lua: sys:sensitivity of a closed loop (the built-in PID;
-- src/sim/sens.c's samples, docs/MODEL.md section 12). At each sample the held
-- output's sensitivity jumps by the PID law's derivative (through x's sensitivity,
-- the gain, the integrator's and filter's own sensitivities); between samples it
-- moves the RHS. Checked against central differences of closed-loop runs, for plant
-- parameters and the gains; then the steady state a PI reaches, and refusals.
local hyd = require "hyd"
local helpers = require "helpers"
local S = hyd.signal

local base = hyd.presets.tm101644()
local REF = 0.5 + 1.0 * S.step(0.05)     -- 1 in up from the lower stop, held
local KP, KI, KD, RATE = 0.45, 0.6, 0.001, 1000
local COLS = { "x", "xdot", "pcap", "ycmd" }
local SOLVER = { rtol = 1e-10 }
local T, DT, N = 0.6, 1e-3, 120          -- compared on N samples (multiples of output_dt)

local function pid(g)
  g = g or {}
  return hyd.controller.pid{ kp = g.kp or KP, ki = g.ki or KI, kd = g.kd or KD, rate_hz = RATE }
end

-- Central differences of closed-loop runs at relative step rel: plant paths move the
-- parameter set, controller paths the PID's gain.
local function central(path, rel)
  local s, k = path:match("^(.-)%.(.+)$")
  local function run_at(sign)
    local p, g = base, {}
    local v = s == "controller" and ({ kp = KP, ki = KI, kd = KD })[k] or base[s][k]
    local h = rel * math.abs(v)
    if s == "controller" then g[k] = v + sign * h
    else p = hyd.merge(base, { [s] = { [k] = v + sign * h } }) end
    return hyd.system(p):simulate{ reference = REF, controller = pid(g), t_end = T, output_dt = DT,
      solver = SOLVER }, h
  end
  local rp, h = run_at(1)
  local rm = run_at(-1)
  assert.are.equal("ok", rp.status)
  assert.are.equal("ok", rm.status)
  return function(c, t) return (rp:at(t, c) - rm:at(t, c)) / (2 * h) end
end

describe("sys:sensitivity in closed loop (hyd.controller.pid)", function()
  local PARAMS = { "valve.rated_flow", "fluid.bulk_modulus", "controller.kp", "controller.ki" }

  it("agrees with central differences of closed-loop runs, plant and gains", function()
    local run = hyd.system(base):sensitivity{ reference = REF, controller = pid(), t_end = T,
      output_dt = DT, solver = SOLVER, params = PARAMS, columns = COLS }
    assert.are.equal("ok", run.status)
    assert.are.equal(0, run.sensitivity.nondiff)
    -- every sample of the controller is a stop whose jump is applied
    assert.is_true(run.sensitivity.jumps >= run.stats.samples - 1)
    -- the run itself is a closed loop's: it follows the reference
    assert.is.near(1.5, run:at(T, "x"), 0.05)
    for _, path in ipairs(PARAMS) do
      local f1, f2 = central(path, 1e-4), central(path, 2.5e-5)
      for _, c in ipairs(COLS) do
        local size, worst = 0, 0
        for i = 1, N do size = math.max(size, math.abs(f1(c, i * T / N))) end
        assert.is_true(size > 0)
        for i = 1, N do
          local t = i * T / N
          local s, fd = run:at(t, "d(" .. c .. ")/d(" .. path .. ")"), f1(c, t)
          -- to the sensitivity's size over the run, plus the differences' own accuracy
          -- (two steps compared) where an event of the perturbed runs straddles t
          local tol = 1e-4 * size + 3 * math.abs(fd - f2(c, t))
          assert(math.abs(s - fd) <= tol, ("d(%s)/d(%s) at t = %g: %.9g vs FD %.9g (size %.3g)")
            :format(c, path, t, s, fd, size))
          worst = math.max(worst, math.abs(s - fd) / size)
        end
        -- measured: 6e-7 (x, ycmd) to 2e-5 (xdot, pcap) of the size
        assert(worst < 1e-4, ("d(%s)/d(%s): worst %.3g of its size"):format(c, path, worst))
      end
    end
  end)

  it("the held output's sensitivity is the PID law's derivative at each sample", function()
    -- a P controller (no filter, no integrator, no derivative): u_k = kp (ref - x_k) at the
    -- sample, held, so d(ycmd)/d(kp) = (ref - x_k) - kp d(x)/d(kp) at t_k exactly
    local p = { kp = KP, ki = 0, kd = 0 }
    local run = hyd.system(base):sensitivity{ reference = REF, controller = hyd.controller.pid(p),
      t_end = 0.2, output_dt = DT, solver = SOLVER, params = { "controller.kp" }, columns = { "x", "ycmd" } }
    assert.are.equal("ok", run.status)
    local checked = 0
    for k = 60, 200, 7 do
      local t = k * DT
      local e, u = run:at(t, "ref") - run:at(t, "x"), run:at(t, "ycmd")
      if math.abs(u) < 1 then   -- not clamped
        local want = e - KP * run:at(t, "d(x)/d(controller.kp)")
        assert.is.near(want, run:at(t, "d(ycmd)/d(controller.kp)"), 1e-12 + 1e-9 * math.abs(want))
        checked = checked + 1
      end
    end
    assert.is_true(checked > 10)
  end)

  it("a PI's steady state does not depend on kp or the plant; a P's error does", function()
    -- no overlap, no friction; seal leakage 1e-3 in^3/s/psi: the held load leaks through
    -- the piston, so the valve must stay open by u_ss to hold it. A P loop then rests
    -- at e = u_ss/kp (d(x)/d(kp) = e/kp, up to the slow drift of the accumulator that
    -- the leak drains); a PI's integrator holds u_ss and e -> 0, so x -> ref whatever kp
    -- or the valve's rated flow: their sensitivities -> 0.
    local p = hyd.merge(base, { valve = { deadband = 0 },
      actuator = { coulomb = 0, stick_force = 0, leakage = 1e-3 } })
    local function at_end(ki)
      local run = hyd.system(p):sensitivity{ reference = REF, controller = pid{ ki = ki, kd = 0 },
        t_end = 4, output_dt = 1e-2, solver = SOLVER, params = { "controller.kp", "valve.rated_flow" },
        columns = { "x" } }
      assert.are.equal("ok", run.status)
      local peak = math.max(run:max("d(x)/d(controller.kp)"), -run:min("d(x)/d(controller.kp)"))
      return run, peak
    end
    local pi, pi_peak = at_end(4)
    local pr = at_end(0)
    local e_p = 1.5 - pr:at(4, "x")
    assert.is_true(e_p > 5e-4)                           -- the P loop's error stays
    assert.is.near(e_p / KP, pr:at(4, "d(x)/d(controller.kp)"), 0.15 * e_p / KP)
    assert.is_true(math.abs(1.5 - pi:at(4, "x")) < 0.05 * e_p)
    assert.is_true(math.abs(pi:at(4, "d(x)/d(controller.kp)")) < 1e-3 * pi_peak)
    assert.is_true(math.abs(pi:at(4, "d(x)/d(controller.kp)")) < 0.05 * pr:at(4, "d(x)/d(controller.kp)"))
    assert.is_true(math.abs(pi:at(4, "d(x)/d(valve.rated_flow)"))
      < 0.05 * math.abs(pr:at(4, "d(x)/d(valve.rated_flow)")))
  end)

  it("hyd.sensitivity.jacobian takes the gains at x (hyd.fit's sensitivity Jacobian)", function()
    local names, x = { "controller.kp", "valve.rated_flow" }, { 0.5, 1.1 * base.valve.rated_flow }
    local times = { 0.1, 0.2, 0.3 }
    local J = hyd.sensitivity.jacobian{ params = base, paths = names, x = x, reference = REF,
      controller = pid(), t_end = 0.3, output_dt = DT, solver = SOLVER, times = times, columns = { "x" } }
    assert.are.equal("ok", J.status)
    -- the run of the set and the PID with x put in, bit for bit
    local run = hyd.system(hyd.merge(base, { valve = { rated_flow = x[2] } })):sensitivity{
      reference = REF, controller = pid{ kp = 0.5 }, t_end = 0.3, output_dt = DT, solver = SOLVER,
      params = names, columns = { "x" } }
    for k, row in ipairs(J.rows) do
      assert.are.equal(run:at(row.t, "x"), J.y[k])
      for j, name in ipairs(names) do
        assert.are.equal(run:at(row.t, "d(x)/d(" .. name .. ")"), J.jac[k][j])
      end
    end
    assert.are_not.equal(J.y[1], hyd.sensitivity.jacobian{ params = base, paths = names,
      x = { KP, x[2] }, reference = REF, controller = pid(), t_end = 0.3, output_dt = DT,
      solver = SOLVER, times = times, columns = { "x" } }.y[1])
  end)

  it("a set with axes: one axis closed, one open on the same supply", function()
    -- a1 follows REF under its PID, a2 (a smaller bore) runs open loop; they share the
    -- accumulator, so a1's gain moves a2 through pacc (cross-axis). The cross-axis
    -- sensitivities are small (d(a2.x)/d(kp) 2e-3 of d(a1.x)/d(kp)): atol 1e-11 keeps
    -- their error test below what is compared (at the default atol they are off by
    -- 3e-4 of their size, within CVODES's atol/|p|). (a2's friction moves a1 by 8e-9
    -- in/lbf, below what differences of runs resolve: not compared.)
    local SET = hyd.merge(base, { axes = { { name = "a1" }, { name = "a2", actuator = { bore = 2.5 } } } })
    local CMD = 0.3 * (S.step(0.1) - S.step(0.4))
    local AP = { "axes.a1.controller.kp", "axes.a1.valve.rated_flow", "fluid.bulk_modulus" }
    local SA = { rtol = 1e-10, atol = 1e-11 }
    local AC = { "a1.x", "a1.ycmd", "a1.pcap", "a2.x", "pacc" }
    local TA = 0.5
    local function sim(set, kp)
      return hyd.system(set):simulate{ controller = { a1 = pid{ kp = kp } }, reference = { a1 = REF },
        command = { a2 = CMD }, t_end = TA, output_dt = DT, solver = SA }
    end
    local run = hyd.system(SET):sensitivity{ controller = { a1 = pid() }, reference = { a1 = REF },
      command = { a2 = CMD }, t_end = TA, output_dt = DT, solver = SA, params = AP, columns = AC }
    assert.are.equal("ok", run.status)
    assert.are.equal(0, run.sensitivity.nondiff)
    local function fd(path, rel)
      -- (a1's and a2's sections are base's but for a2's bore)
      local s, k = path:match("([^.]+)%.([^.]+)$")
      local v = s == "controller" and KP or base[s][k]
      local h = rel * v
      local rp, rm
      if path == "axes.a1.controller.kp" then rp, rm = sim(SET, KP + h), sim(SET, KP - h)
      else rp, rm = sim(hyd.merge(SET, { [path] = v + h }), KP), sim(hyd.merge(SET, { [path] = v - h }), KP) end
      return function(c, t) return (rp:at(t, c) - rm:at(t, c)) / (2 * h) end
    end
    for _, path in ipairs(AP) do
      local f1, f2 = fd(path, 1e-4), fd(path, 2.5e-5)
      for _, c in ipairs(AC) do
        local size = 0
        for i = 1, 100 do size = math.max(size, math.abs(f1(c, i * TA / 100))) end
        assert.is_true(size > 0, c .. "/" .. path)
        for i = 1, 100 do
          local t = i * TA / 100
          local s, d = run:at(t, "d(" .. c .. ")/d(" .. path .. ")"), f1(c, t)
          assert(math.abs(s - d) <= 1e-4 * size + 3 * math.abs(d - f2(c, t)),
            ("d(%s)/d(%s) at t = %g: %.9g vs FD %.9g (size %.3g)"):format(c, path, t, s, d, size))
        end
      end
    end
    local sys = hyd.system(SET)
    local o = { controller = { a1 = pid() }, reference = { a1 = REF }, command = { a2 = CMD }, t_end = 0.1,
      params = { "fluid.bulk_modulus" } }
    local function with(k, v) return helpers.with(o, k, v) end
    helpers.raises("params[1] = \"controller.kp\": a set with axes has a controller per axis: its gains "
      .. "are axes.<axis>.controller.kp", sys.sensitivity, sys, with("params", { "controller.kp" }))
    helpers.raises("params[1] = \"axes.a2.controller.kp\" is a controller gain: it needs a closed loop",
      sys.sensitivity, sys, with("params", { "axes.a2.controller.kp" }))
    helpers.raises("columns[1] = 'a2.ycmd' is the command (an input)", sys.sensitivity, sys,
      with("columns", { "a2.ycmd" }))
  end)

  it("hyd.fit estimates one axis's gain through the sensitivities", function()
    local SET = hyd.merge(base, { axes = { { name = "a1" }, { name = "a2", actuator = { bore = 2.5 } } } })
    local CMD = 0.3 * (S.step(0.1) - S.step(0.4))
    local o = { reference = { a1 = REF }, command = { a2 = CMD }, t_end = 0.3, output_dt = 2e-3,
      solver = { rtol = 1e-9 } }
    o.controller = { a1 = pid{ kp = 0.35 } }
    local data = hyd.system(SET):simulate(o)
    local f = hyd.fit{ params = SET, data = data, reference = o.reference, command = o.command,
      controller = { a1 = pid() }, solver = o.solver, progress = false, match = { ["a1.x"] = 1 },
      estimate = { ["axes.a1.controller.kp"] = { 0.1, 1.0 } } }
    assert.are.equal("sensitivity", f.jacobian)
    assert.is.near(0.35, f.estimates["axes.a1.controller.kp"], 1e-6 * 0.35)
  end)

  it("refuses what it cannot differentiate, by name", function()
    local sys = hyd.system(base)
    local function opts(o)
      local t = { reference = REF, controller = pid(), t_end = 0.1, params = { "controller.kp" } }
      for k, v in pairs(o) do t[k] = v end
      return t
    end
    helpers.raises("a Lua controller's law is a Lua function", sys.sensitivity, sys,
      opts{ controller = { rate_hz = 100, update = function() return 0 end } })
    helpers.raises("params[1] = \"controller.rate_hz\": expected controller.kp, controller.ki or controller.kd",
      sys.sensitivity, sys, opts{ params = { "controller.rate_hz" } })
    helpers.raises("params[2] = \"controller.kp\" is params[1] again", sys.sensitivity, sys,
      opts{ params = { "controller.kp", "controller.kp" } })
    helpers.raises("params[1] = \"controller.kp\" is a controller gain: it needs a closed loop",
      sys.sensitivity, sys, { command = 0.1, t_end = 0.1, params = { "controller.kp" } })
    helpers.raises("give either command (open loop) or reference and controller", sys.sensitivity, sys,
      opts{ command = 0.1 })
    helpers.raises("a controller needs a reference", sys.sensitivity, sys,
      { controller = pid(), t_end = 0.1, params = { "controller.kp" } })
    helpers.raises("reference needs a controller", sys.sensitivity, sys,
      { reference = REF, t_end = 0.1, params = { "valve.rated_flow" } })
    helpers.raises("columns[1] = 'ycmd' is the command (an input)", sys.sensitivity, sys,
      { command = 0.1, t_end = 0.1, params = { "valve.rated_flow" }, columns = { "ycmd" } })
  end)
end)
