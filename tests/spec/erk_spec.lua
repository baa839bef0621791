-- erk_spec.lua: solver = { method = "erk", pair = "bs3" | "dp5", rtol, atol }, the
-- adaptive embedded Runge-Kutta pairs (src/sim/erk.c): the error against a tight
-- BDF run falls as rtol tightens, with each pair's order; the paper's six runs
-- keep BDF's events (the event-by-event comparison, roots and modes, is
-- tests/c/test_erk.c); the statistics; closed loop and Lua commands; and the
-- option checks, by name.
local hyd = require "hyd"
local helpers = require "helpers"
local S = hyd.signal

local cases = hyd.presets.tm101644_cases()
local systems = {
  table1 = hyd.system(hyd.presets.tm101644()),
  listing = hyd.system(hyd.presets.tm101644{ variant = "listing" }),
}

local function maxdx(a, b)
  local A, B = a:get("x"), b:get("x")
  assert.are.equal(#A, #B)
  local m = 0
  for i = 1, #A do m = math.max(m, math.abs(A[i] - B[i])) end
  return m
end

local function run(sys, c, solver)
  return sys:simulate{ command = c.command, t_end = c.t_end, output_dt = 1e-3, solver = solver }
end

-- The times at which the stuck column changes, and to what.
local function stuck_changes(r)
  local t, s, out = r:get("t"), r:get("stuck"), {}
  for i = 2, #s do
    if s[i] ~= s[i - 1] then out[#out + 1] = { t = t[i], to = s[i] } end
  end
  return out
end

describe("method erk", function()
  local refs = {}
  local function ref(variant, c)
    local key = variant .. c.name
    refs[key] = refs[key] or run(systems[variant], c, { rtol = 1e-10 })
    return refs[key]
  end

  for _, pair in ipairs { "bs3", "dp5" } do
    it("converges on case 1 as rtol tightens (" .. pair .. ")", function()
      for _, variant in ipairs { "table1", "listing" } do
        local r0 = ref(variant, cases[1])
        local prev = math.huge
        local errs = {}
        for _, rtol in ipairs { 1e-4, 1e-5, 1e-6, 1e-7 } do
          local r = run(systems[variant], cases[1], { method = "erk", pair = pair, rtol = rtol })
          assert.are.equal("ok", r.status)
          local dx = maxdx(r, r0)
          errs[#errs + 1] = string.format("%g: %.2e", rtol, dx)
          -- tolerance proportionality: the global error stays within 10 rtol (in)
          assert.is_true(dx <= 10 * rtol, variant .. " " .. table.concat(errs, ", "))
          -- and falls: a tenth of rtol takes off at least half of it
          assert.is_true(dx < 0.5 * prev, variant .. " " .. table.concat(errs, ", "))
          prev = dx
        end
      end
    end)
  end

  it("keeps BDF's events on every paper run (both pairs, rtol 1e-5)", function()
    for _, variant in ipairs { "table1", "listing" } do
      for _, c in ipairs(cases) do
        local bdf = run(systems[variant], c, {})
        for _, pair in ipairs { "bs3", "dp5" } do
          local r = run(systems[variant], c, { method = "erk", pair = pair, rtol = 1e-5 })
          local what = variant .. " " .. c.name .. " " .. pair
          assert.are.equal(bdf.stats.events, r.stats.events, what)
          -- the piston sticks and breaks free in the same samples
          local a, b = stuck_changes(bdf), stuck_changes(r)
          assert.are.equal(#a, #b, what)
          for i = 1, #a do
            assert.are.equal(a[i].to, b[i].to, what)
            assert.is.near(a[i].t, b[i].t, 1.5e-3, what)
          end
          assert.is_true(maxdx(r, ref(variant, c)) <= 1e-4, what)
        end
      end
    end
  end)

  it("reports its statistics", function()
    local r = run(systems.table1, cases[1], { method = "erk" })
    local st = r.stats
    assert.is_true(st.steps > 0)
    -- bs3: three new stages per step (FSAL), one more per restart's first
    -- derivative and initial-step estimate, and the rejected attempts
    assert.is_true(st.rhs_evals >= 3 * st.steps)
    assert.is_true(st.root_evals >= st.steps)   -- g at every step's end
    assert.are.equal(0, st.jac_evals)
    assert.is_true(st.err_test_fails >= 0)
    assert.is_true(st.events > 0 and st.restarts >= st.events)
    assert.are.equal(1001, #r)
  end)

  it("is the same run for its default and pair = \"bs3\", rtol 1e-6", function()
    local a = run(systems.table1, cases[1], { method = "erk" })
    local b = run(systems.table1, cases[1], { method = "erk", pair = "bs3", rtol = 1e-6 })
    assert.are.equal(0, maxdx(a, b))
  end)

  it("runs a closed loop, a Lua command (its step cap) and a load force", function()
    local pid = hyd.controller.pid{ kp = 0.45, ki = 0.6, kd = 0.001 }
    local lift = 0.5 + 8 * S.step(0.1)
    local a = systems.table1:simulate{ reference = lift, controller = pid, t_end = 1.5,
                                       solver = { method = "erk", rtol = 1e-7 } }
    local b = systems.table1:simulate{ reference = lift, controller = pid, t_end = 1.5,
                                       solver = { rtol = 1e-9 } }
    assert.are.equal("ok", a.status)
    assert.is_true(maxdx(a, b) < 1e-4)
    local f = function(t) return (t >= 0.2 and t < 0.25) and 0.3 or 0 end
    local pulse = systems.table1:simulate{ command = 0.3 * S.pulse{ 0.2, 0.05 }, t_end = 0.6 }
    local r = systems.table1:simulate{ command = f, t_end = 0.6, solver = { method = "erk" } }
    assert.are.equal("ok", r.status)
    assert.is.near(pulse:at(0.6, "x"), r:at(0.6, "x"), 1e-4)
    local lf = systems.table1:simulate{ command = cases[1].command, load_force = -500 * S.step(0.5),
                                        solver = { method = "erk" } }
    local lb = systems.table1:simulate{ command = cases[1].command, load_force = -500 * S.step(0.5),
                                        solver = { rtol = 1e-9 } }
    assert.is_true(maxdx(lf, lb) < 1e-4)
  end)
end)

describe("method erk's options", function()
  local sys = systems.table1
  local function sim(solver)
    return function() sys:simulate{ command = cases[1].command, t_end = 0.1, solver = solver } end
  end

  it("refuses an unknown pair, naming the pairs", function()
    helpers.raises('simulate: solver: pair must be "bs3" or "dp5", got dp4',
      sim{ method = "erk", pair = "dp4" })
    helpers.raises('pair must be "bs3" or "dp5", got 5', sim{ method = "erk", pair = 5 })
    helpers.raises("unknown option 'pairs'; did you mean pair?", sim{ method = "erk", pairs = "bs3" })
  end)

  it("refuses rtol <= 0 and a bad atol", function()
    for _, rtol in ipairs { 0, -1e-6, 0 / 0 } do
      helpers.raises("simulate: solver: rtol must be a finite number > 0", sim{ method = "erk", rtol = rtol })
    end
    helpers.raises("solver.atol: unknown option 'xx'", sim{ method = "erk", atol = { xx = 1 } })
    helpers.raises("atol must be a finite number > 0", sim{ method = "erk", atol = -1 })
  end)

  it("refuses the options of other methods, and pair elsewhere", function()
    helpers.raises('dt is used only by method "rk4"', sim{ method = "erk", dt = 1e-3 })
    helpers.raises('max_order is not used by method "erk"', sim{ method = "erk", max_order = 3 })
    helpers.raises('pair is used only by method "erk"', sim{ pair = "dp5" })
    helpers.raises('pair is used only by method "erk"', sim{ method = "rk4", pair = "bs3" })
  end)

  it("reports max_steps as a failed run with its rows", function()
    local r = sys:simulate{ command = cases[1].command, solver = { method = "erk", max_steps = 40 } }
    assert.are.equal("failed", r.status)
    assert.matches("more than max_steps = 40 steps", r.message, 1, true)
    assert.is_true(#r > 1)
  end)

  it("takes h0 and hmax: hmax caps every step", function()
    local r = sys:simulate{ command = cases[1].command, solver = { method = "erk", hmax = 1e-3 } }
    assert.is_true(r.stats.steps >= 1000)
    local q = sys:simulate{ command = cases[1].command, solver = { method = "erk", h0 = 1e-7 } }
    assert.are.equal("ok", q.status)
  end)
end)
