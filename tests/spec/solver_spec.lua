-- solver_spec.lua: solver = { method = "rk4", dt = ... }, ACSL's fixed-step RK4:
-- agreement with BDF, fourth-order convergence, events inside a step, the step
-- grid and its statistics, and the option checks.
--
-- The agreement bound, derived: the fastest modes at mid-stroke are the valve
-- (1/tau = 157 1/s) and the hydraulic resonance (wn = 103 rad/s, eq. 25). RK4's
-- error per step on a mode lambda is about |lambda dt|^5 / 120 of its amplitude:
-- at dt = 1e-4 s that is (0.0157)^5 / 120 = 8e-12, over 1e4 steps < 1e-7 of an
-- ~8 in motion, i.e. < 1e-6 in; events are located to ~1e-13 s on a 4th-order
-- interpolant, so they add less. BDF at rtol 1e-9 has atol(x) = 1e-9 in. We allow
-- 1e-5 in (10x margin on the estimate; the brief's requirement is 1e-3 in).
local hyd = require "hyd"
local S = hyd.signal

local sys = hyd.system(hyd.presets.tm101644())
local case1 = 0.3 * (S.step(0.2) - S.step(0.7))

local function maxdiff(a, b, name, tmax)
  local A, B, T = a:get(name), b:get(name), a:get("t")
  assert.are.equal(#A, #B)
  local m = 0
  for i = 1, #A do
    if not tmax or T[i] <= tmax then m = math.max(m, math.abs(A[i] - B[i])) end
  end
  return m
end

local function rk4(dt, t_end, out)
  return sys:simulate{ command = case1, t_end = t_end or 1.0, output_dt = out or 1e-3,
                       solver = { method = "rk4", dt = dt } }
end

describe("method rk4", function()
  it("agrees with BDF at rtol 1e-9 within the derived bound at dt = 1e-4", function()
    local ref = sys:simulate{ command = case1, t_end = 1.0, output_dt = 1e-3,
                              solver = { rtol = 1e-9 } }
    local r = rk4(1e-4)
    assert.are.equal("ok", r.status)
    assert.are.equal(ref.stats.events, r.stats.events)
    assert.is_true(maxdiff(r, ref, "x") <= 1e-5)
    assert.is_true(maxdiff(r, ref, "xdot") <= 1e-3)      -- in/s, ~17 in/s peak
  end)

  it("converges at fourth order when dt is halved", function()
    -- Richardson: e(dt) ~ max |x(dt) - x(dt/2)| up to t = 0.65 s (after breakaway
    -- at 0.2 s, before the valve closes), where the event sequence is the same.
    local r1, r2, r3 = rk4(2e-4), rk4(1e-4), rk4(5e-5)
    local e1, e2 = maxdiff(r1, r2, "x", 0.65), maxdiff(r2, r3, "x", 0.65)
    local p = math.log(e1 / e2, 2)
    assert.is_true(p > 3.5 and p < 4.6, "observed order " .. p)
  end)

  it("fires the events: breakaway after the step, sticking again by the end of 3 s", function()
    local r = rk4(1e-4, 3.0, 1e-2)
    assert.are.equal("ok", r.status)
    assert.are.equal(1, r:at(0.1, "stuck"))
    assert.are.equal(0, r:at(0.5, "stuck"))
    assert.are.equal(1, r:at(3.0, "stuck"))
    assert.is_true(r.stats.events >= 2)
    local xdot = r:get("xdot")
    assert.are.equal(0, xdot[#xdot])
  end)

  it("steps on the grid n*dt, split at breakpoints and events, and counts its work", function()
    local r = rk4(1e-3)
    local st = r.stats
    -- every restart (breakpoints 0.2 and 0.7, each event) splits one grid step
    assert.is_true(st.steps >= 1000 and st.steps <= 1000 + st.restarts)
    -- 3 stages + the end derivative per step, one derivative per (re)start
    assert.are.equal(4 * st.steps + st.restarts + 1, st.rhs_evals)
    assert.are.equal(0, st.jac_evals)
    assert.is_true(st.root_evals >= st.steps)
    assert.are.equal(1001, #r)
  end)

  it("gives the same samples whatever the output interval", function()
    local fine, coarse = rk4(1e-4, 1.0, 1e-3), rk4(1e-4, 1.0, 0.1)
    assert.is.near(fine:at(0.5, "x"), coarse:at(0.5, "x"), 1e-12)
    assert.is.near(fine:at(1.0, "pcap"), coarse:at(1.0, "pcap"), 1e-9)
  end)

  it("defaults dt to 1e-4 s", function()
    local a = sys:simulate{ command = case1, t_end = 0.3, solver = { method = "rk4" } }
    local b = sys:simulate{ command = case1, t_end = 0.3, solver = { method = "rk4", dt = 1e-4 } }
    assert.are.equal(b.stats.steps, a.stats.steps)
    assert.are.equal(b:at(0.3, "x"), a:at(0.3, "x"))
  end)
end)

describe("solver options", function()
  local function sim(solver, t_end)
    return function()
      sys:simulate{ command = case1, t_end = t_end or 1.0, solver = solver }
    end
  end

  it("rejects a bad dt", function()
    for _, dt in ipairs { 0, -1e-3, 0 / 0, math.huge } do
      local ok, err = pcall(sim{ method = "rk4", dt = dt })
      assert.is_false(ok)
      assert.matches("simulate: solver: dt must be a finite number > 0", err, 1, true)
    end
    local ok, err = pcall(sim{ method = "rk4", dt = "1e-3" })
    assert.is_false(ok)
    assert.matches("dt must be a number, got string", err, 1, true)
    ok, err = pcall(sim({ method = "rk4", dt = 2 }, 1.0))
    assert.is_false(ok)
    assert.matches("dt must be <= t_end", err)
  end)

  it("rejects CVODE's options for rk4 and dt for CVODE's methods", function()
    local ok, err = pcall(sim{ method = "rk4", dt = 1e-3, rtol = 1e-6 })
    assert.is_false(ok)
    assert.matches("rtol is not used by method \"rk4\"", err)
    ok, err = pcall(sim{ method = "bdf", dt = 1e-3 })
    assert.is_false(ok)
    assert.matches("dt is used only by method \"rk4\"", err)
    ok = pcall(sim{ dt = 1e-3 })
    assert.is_false(ok)
    ok, err = pcall(sim{ method = "euler" })
    assert.is_false(ok)
    assert.matches('method must be "bdf", "adams", "rk4" or "erk", got euler', err, 1, true)
  end)

  it("reports max_steps as a failed run, not an error", function()
    local r = sys:simulate{ command = case1, t_end = 1.0, solver = { method = "rk4", dt = 1e-3, max_steps = 100 } }
    assert.are.equal("failed", r.status)
    assert.matches("max_steps", r.message)
    assert.is_true(#r > 1)
  end)

  it("runs a Lua function command with rk4 and raises its error at the boundary", function()
    local r = sys:simulate{ command = function(t) return t >= 0.2 and 0.3 or 0 end, t_end = 0.5,
                            solver = { method = "rk4", dt = 1e-3 } }
    assert.are.equal("ok", r.status)
    local ok, err = pcall(sys.simulate, sys, { command = function(t) if t > 0.1 then error("boom") end return 0 end,
                                              t_end = 0.5, solver = { method = "rk4", dt = 1e-3 } })
    assert.is_false(ok)
    assert.matches("boom", err)
  end)
end)
