-- axes_spec.lua: several axes on one hydraulic supply through the Lua API (issue 15):
-- N identical axes on an ideal supply are N copies of the single-axis run; on one
-- accumulator they draw it down further than either alone, and the oil it delivers
-- is what the axes' chambers took in; per-axis inputs and columns by name; the
-- linearisation names each axis's states and shows the modes the supply couples.
local hyd = require("hyd")
local helpers = require("helpers")
local S = hyd.signal

local P = hyd.presets.tm101644()
local CASE1 = 0.3 * (S.step(0.2) - S.step(0.7))

-- The paper's axis n times on the paper's supply (list form, names a1 ... an).
local function n_axes(p, n)
  local list = {}
  for k = 1, n do list[k] = { name = "a" .. k } end
  return hyd.merge(p, { axes = list })
end

local function all(n, v)
  local t = {}
  for k = 1, n do t["a" .. k] = v end
  return t
end

-- Columns of the table by scope (src/model/columns.c), shown in an in-lbf open-loop
-- run of a cylinder without segmented lines.
local function shown(c) return c.when == "always" end
local function count_scope(pred)
  local n = 0
  for _, c in ipairs(hyd.column_table) do if shown(c) and pred(c.scope) then n = n + 1 end end
  return n
end

-- Each axis's x against the single axis's: the largest difference.
local function max_dx(run, n, single)
  local x1, worst = single:get("x"), 0
  for k = 1, n do
    local x = run:get("a" .. k .. ".x")
    assert.equal(#x1, #x)
    for i = 1, #x1 do worst = math.max(worst, math.abs(x[i] - x1[i])) end
  end
  return worst
end

describe("N identical axes with the same command on an ideal supply", function()
  local ideal = hyd.merge(P, { supply = { kind = "ideal" } })
  local rk4 = { method = "rk4", dt = 1e-4 }
  local single = hyd.system(ideal):simulate{ command = CASE1, t_end = 1, output_dt = 1e-3, solver = rk4 }
  local single_bdf = hyd.system(ideal):simulate{ command = CASE1, t_end = 1, output_dt = 1e-3 }

  for _, n in ipairs { 1, 2, 6 } do
    it("reproduce the single-axis run, n = " .. n, function()
      local sys = hyd.system(n_axes(ideal, n))
      -- fixed steps: each axis does the single axis's arithmetic, so exactly
      local run = sys:simulate{ command = all(n, CASE1), t_end = 1, output_dt = 1e-3, solver = rk4 }
      assert.equal("ok", run.status)
      local d = max_dx(run, n, single)
      assert.is_true(d <= 1e-9, string.format("rk4: max |dx| = %.3g in", d))
      -- the shared supply delivers the sum of the axes' flows
      assert.is.rel_near(n * single:max("qsup"), run:max("qsup"), 1e-9)
      -- error-controlled steps too: the norm is the largest of the axes' one-axis
      -- norms, the Jacobian's increments one-axis ones (docs/MODEL.md section 14),
      -- with the one-axis run's dense LU (linear_solver = "auto" takes band or
      -- sparse for 24 states and more: other roundings, the same solution to the
      -- solver's tolerance)
      local bdf = sys:simulate{ command = all(n, CASE1), t_end = 1, output_dt = 1e-3,
        solver = { linear_solver = "dense" } }
      d = max_dx(bdf, n, single_bdf)
      assert.is_true(d <= 1e-9, string.format("bdf: max |dx| = %.3g in", d))
      local auto = sys:simulate{ command = all(n, CASE1), t_end = 1, output_dt = 1e-3 }
      d = max_dx(auto, n, single_bdf)
      assert.is_true(d <= 1e-4, string.format("bdf, auto: max |dx| = %.3g in", d))
    end)
  end
end)

describe("two axes on one accumulator", function()
  local p = hyd.merge(P, { axes = { big = {}, small = { actuator = { bore = 1.5, rod = 0.75, weight_load = 800 } } } })
  local sys = hyd.system(p)
  local both = sys:simulate{ command = { big = CASE1, small = CASE1 }, t_end = 1, output_dt = 1e-3 }
  local big = sys:simulate{ command = { big = CASE1 }, t_end = 1, output_dt = 1e-3 }
  local small = sys:simulate{ command = { small = CASE1 }, t_end = 1, output_dt = 1e-3 }

  it("draw it down further than either alone", function()
    local p0 = both:get("pacc")[1]
    local dip_both, dip_big, dip_small = p0 - both:min("pacc"), p0 - big:min("pacc"), p0 - small:min("pacc")
    assert.is_true(dip_big > 1 and dip_small > 1, "each alone dips the supply")
    -- more than the larger single dip, by about the smaller one's draw
    assert.is_true(dip_both > dip_big + 0.5 * dip_small, string.format("%g vs %g, %g", dip_both, dip_big, dip_small))
    assert.is_true(both:max("delvol") > big:max("delvol") + 0.9 * small:max("delvol"))
  end)

  it("hold an axis without a command at neutral", function()
    local x, yv = big:get("small.x"), big:get("small.yv")
    for i = 1, #x do
      assert.equal(x[1], x[i])
      assert.equal(0, yv[i])
    end
    assert.equal(0, big:max("small.qsup"))
  end)

  it("deliver the oil the axes' chambers took in while their valves were open", function()
    -- The listing's supply flow is the displacement of the chamber the valve opens
    -- to the supply (QSUP = QCAP = ACAP XDOT while the spool is past the deadband,
    -- docs/MODEL.md): the accumulator's DELVOL is then the sum over the axes of
    -- ACAP (x(t_shut) - x(t_open)), the cap chambers' volume change between the
    -- instants their spools crossed +DBAND (y > 0), found on the samples.
    local run = sys:simulate{ command = { big = CASE1, small = CASE1 }, t_end = 1, output_dt = 1e-4,
      solver = { rtol = 1e-9 } }
    local t = run:get("t")
    local sum = 0
    for _, a in ipairs { "big", "small" } do
      local x, v, yv = run:get(a .. ".x"), run:get(a .. ".xdot"), run:get(a .. ".yv")
      local function open(i) return yv[i] - P.valve.deadband end   -- unclipped, smooth
      -- x where the spool crosses the deadband between samples i - 1 and i: the
      -- crossing interpolated linearly, x by its cubic Hermite (x and xdot) there
      local function x_at_crossing(i)
        local w, h = open(i - 1) / (open(i - 1) - open(i)), t[i] - t[i - 1]
        return (2 * w ^ 3 - 3 * w ^ 2 + 1) * x[i - 1] + (w ^ 3 - 2 * w ^ 2 + w) * h * v[i - 1]
          + (3 * w ^ 2 - 2 * w ^ 3) * x[i] + (w ^ 3 - w ^ 2) * h * v[i]
      end
      local x_open, x_shut
      for i = 2, #t do
        if open(i - 1) <= 0 and open(i) > 0 then x_open = x_at_crossing(i) end
        if open(i - 1) > 0 and open(i) <= 0 then x_shut = x_at_crossing(i) end
      end
      assert.is_true(x_open ~= nil and x_shut ~= nil and x_shut > x_open + 1)
      sum = sum + sys:derived(a).acap * (x_shut - x_open)
    end
    local delvol = run:get("delvol")
    assert.is.rel_near(sum, delvol[#delvol], 1e-6)
    -- and the shared total is the sum of each axis's own draw
    local q, qb, qs = run:get("qsup"), run:get("big.qsup"), run:get("small.qsup")
    for i = 1, #q, 97 do assert.is.near(qb[i] + qs[i], q[i], 1e-9 * (1 + math.abs(q[i]))) end
  end)
end)

describe("per-axis inputs and columns", function()
  local p = n_axes(P, 2)
  local sys = hyd.system(p)

  it("name every per-axis column <axis>.<col> and the shared ones plainly", function()
    local run = sys:simulate{ command = { a1 = CASE1 }, t_end = 0.3, output_dt = 1e-2 }
    local cols = run:columns()
    local per_axis = count_scope(function(s) return s ~= "shared" end)
    local plain = count_scope(function(s) return s ~= "axis" end)
    assert.equal(plain + 2 * per_axis, #cols)
    local seen = {}
    for _, c in ipairs(cols) do seen[c] = true end
    for _, c in ipairs(hyd.column_table) do
      if shown(c) then
        assert.equal(c.scope ~= "axis", seen[c.name] == true, c.name)
        assert.equal(c.scope ~= "shared", seen["a2." .. c.name] == true, "a2." .. c.name)
      end
    end
    assert.equal("t", cols[1])
    assert.equal("in", run:unit("a1.x"))
    assert.equal("m", (hyd.units.column_unit("a1.x", "si")))
    helpers.raises("unknown column a1.pacc", hyd.units.column_unit, "a1.pacc")
    helpers.raises("'a1.x'", run.get, run, "x")
    local path = helpers.tmpdir() .. "/axes.csv"
    assert.is_true(run:write_csv(path, { "t", "a1.x", "pacc" }))
    assert.equal("t [s],a1.x [in],pacc [psig]", assert(io.open(path)):read("l"))
    -- the total supply flow is the sum of the axes' own
    local q, q1, q2 = run:get("qsup"), run:get("a1.qsup"), run:get("a2.qsup")
    for i = 1, #q do assert.is.near(q1[i] + q2[i], q[i], 1e-12 * (1 + math.abs(q[i]))) end
  end)

  it("refuse an unknown axis name with a suggestion, and a single value for several axes", function()
    helpers.raises("simulate: command: unknown axis 'a3'", sys.simulate, sys, { command = { a3 = CASE1 } })
    helpers.raises("did you mean a1?", sys.simulate, sys, { command = { a11 = CASE1 } })
    helpers.raises("a system of 2 axes takes a table by axis name", sys.simulate, sys, { command = CASE1 })
    helpers.raises("simulate: load_force: unknown axis 'b1'", sys.simulate, sys,
      { command = { a1 = CASE1 }, load_force = { b1 = 100 } })
    helpers.raises("command.a1", sys.simulate, sys, { command = { a1 = "fast" } })
  end)

  it("take solver.atol by state name, one axis's entries as <axis>.<state>", function()
    local function steps(atol)
      local run = sys:simulate{ command = { a1 = CASE1 }, t_end = 0.5, output_dt = 1e-2, solver = { atol = atol } }
      assert.equal("ok", run.status)
      return run.stats.steps
    end
    -- a2 idle: a1's x tolerance alone is every axis's x tolerance, a2's alone none
    assert.equal(steps { x = 1e-12 }, steps { ["a1.x"] = 1e-12 })
    assert.are_not.equal(steps {}, steps { ["a1.x"] = 1e-12 })
    assert.equal(steps {}, steps { ["a2.x"] = 1e-12 })
    helpers.raises("simulate: solver.atol: unknown state 'a3.x'", sys.simulate, sys,
      { command = { a1 = CASE1 }, solver = { atol = { ["a3.x"] = 1e-9 } } })
    helpers.raises("did you mean a1.x?", sys.simulate, sys,
      { command = { a1 = CASE1 }, solver = { atol = { ["a1.xx"] = 1e-9 } } })
    helpers.raises('solver.atol["a1.x"] must be a finite number > 0', sys.simulate, sys,
      { command = { a1 = CASE1 }, solver = { atol = { ["a1.x"] = -1 } } })
  end)

  it("takes a single value for a system of one axis, and load_force by axis", function()
    local one = hyd.system(n_axes(P, 1))
    local run = one:simulate{ command = CASE1, load_force = -500, t_end = 0.3, output_dt = 1e-2 }
    assert.equal(-500, run:max("a1.fload"))
    local r2 = sys:simulate{ command = { a1 = CASE1 }, load_force = { a2 = 250 }, t_end = 0.3, output_dt = 1e-2 }
    assert.equal(250, r2:max("a2.fload"))
    assert.equal(0, r2:max("a1.fload"))
  end)

  it("give the SI units of an SI set's run", function()
    local run = hyd.system(hyd.units.params_to_si(p)):simulate{ command = { a1 = CASE1 }, t_end = 0.3,
      output_dt = 1e-2 }
    local ref = sys:simulate{ command = { a1 = CASE1 }, t_end = 0.3, output_dt = 1e-2 }
    assert.equal("m", run:unit("a1.x"))
    assert.is.rel_near(ref:max("a1.x") * 0.0254, run:max("a1.x"), 1e-9)
    assert.is.rel_near(ref:min("pacc") * 6894.757293168361, run:min("pacc"), 1e-9)
  end)
end)

describe("sys:linearize of a system with axes", function()
  -- underlapped valves bleed at null, so their flow depends on the supply pressure,
  -- which the accumulator's state sets: through it the axes are coupled. Horizontal
  -- double-rod cylinders: the equal chamber pressures the open edges hold at null
  -- balance, so each axis has a rest to linearise about. Valves of different
  -- bandwidths, so no two axes share a pole by symmetry alone.
  local lap = { pa = -0.01, pb = -0.01, at = -0.01, bt = -0.01 }
  local function pair(kind, gal)
    local base = hyd.merge(P, { supply = { kind = kind }, accumulator = { volume = gal or 5 },
      valve = { lap = lap }, actuator = { angle_deg = 0, rod_cap = P.actuator.rod } })
    base.valve.deadband = nil
    return hyd.merge(base, { axes = { big = {}, small = { valve = { bandwidth_hz = 40 },
      actuator = { bore = 1.5, rod = 0.75, rod_cap = 0.75, weight_load = 800 } } } })
  end
  local X = { big = 8.5, small = 6 }

  -- How many modes and real poles two axes share (participation >= 5 % each), and
  -- the fastest of them (rad/s).
  local function coupled(lin)
    local n, fastest = 0, 0
    for _, list in ipairs { lin.modes, lin.real_poles } do
      for _, m in ipairs(list) do
        if m.axes then
          local sum = m.axes.supply + m.axes.big + m.axes.small
          assert.is.near(1, sum, 1e-9)
          if m.coupled then
            n = n + 1
            fastest = math.max(fastest, m.wn or math.abs(m.pole))
          end
        end
      end
    end
    return n, fastest
  end

  it("names the states <axis>.<state>, the shared ones plainly", function()
    local sys = hyd.system(pair("accumulator"))
    local lin = sys:linearize{ x = X }
    local st = sys:trim{ x = X }
    local n = 0
    for k in pairs(st) do if k ~= "ycmd" then n = n + 1 end end
    assert.equal(n, #lin.states)
    local names = {}
    for _, s in ipairs(lin.states) do names[s] = true end
    assert.is_true(names["big.x"] and names["small.pcap"])
    for _, s in ipairs(lin.states) do   -- each named after its axis, or shared (the supply's)
      assert.truthy(s:match("^big%.") or s:match("^small%.") or not s:find(".", 1, true), s)
    end
    assert.is.near(8.5, lin.op["big.x"], 1e-12)
    assert.equal(2, #lin.B[1])   -- one input per axis
    assert.is_true(lin.velocity_gain.big > 0 and lin.velocity_gain.small > 0)
  end)

  it("shows the modes a stiff supply node couples, and none on an ideal supply", function()
    -- a 0.002 gal (0.46 in^3) accumulator: its pressure moves with the axes' bleed,
    -- and the axes' pressure modes (poles of 4 to 44 /s here) become shared ones
    local n, fastest = coupled(hyd.system(pair("accumulator", 0.002)):linearize{ x = X })
    assert.is_true(n >= 2 and fastest > 1, string.format("%d coupled, fastest %g /s", n, fastest))
    -- the paper's 5 gal one shares only its own slow discharge (the two axes' bleed
    -- through it, a pole under 0.1 /s): to the axes' dynamics it is an ideal supply
    n, fastest = coupled(hyd.system(pair("accumulator")):linearize{ x = X })
    assert.is_true(n >= 1 and fastest < 0.1, string.format("%d coupled, fastest %g /s", n, fastest))
    assert.equal(0, (coupled(hyd.system(pair("ideal")):linearize{ x = X })))
  end)

  it("refuses an unknown axis and paper_assumptions", function()
    local sys = hyd.system(pair("accumulator"))
    helpers.raises("did you mean small?", sys.linearize, sys, { x = { big = 8, smal = 6 } })
    helpers.raises("linearize: x.small", sys.linearize, sys, { x = { big = 8 } })
    helpers.raises("for a system without axes", sys.linearize, sys, { x = 8, paper_assumptions = true })
  end)
end)

describe("studies of a set with axes", function()
  local p = n_axes(P, 2)

  it("hyd.optimize takes axes.<axis>.<section>.<key> paths", function()
    local seen = {}
    local res = hyd.optimize{ params = p, paths = { "axes.a2.actuator.bore" }, x0 = { 2.0 }, lo = { 1.5 },
      hi = { 2.5 }, max_evals = 3, command = { a1 = CASE1, a2 = CASE1 }, t_end = 0.5, output_dt = 1e-2,
      f = function(run, x)
        seen[#seen + 1] = x[1]
        return -run:max("a2.x")
      end }
    assert.is_true(#seen >= 1)
    assert.equal(res.x[1], res.params.axes[2].actuator.bore)
    assert.equal(2.0, res.params.axes[1].actuator.bore)
  end)

  it("hyd.sweep and hyd.montecarlo vary axes.* paths, each row what sys:simulate gives", function()
    local st = hyd.sweep{ params = p, vary = { ["axes.a2.actuator.bore"] = { 1.5, 2.5 }, ["accumulator.volume"] = { 1, 5 } },
      command = { a1 = CASE1, a2 = CASE1 }, t_end = 1, output_dt = 1e-3, workers = 2,
      outputs = { x2 = "max:a2.x", pmin = "min:pacc", q = "max:qsup", q2 = "max:a2.qsup", steps = "stat:steps" } }
    assert.equal(4, #st)
    for _, r in ipairs(st.rows) do
      assert.equal("ok", r.status)
      local q = hyd.merge(p, { ["axes.a2.actuator.bore"] = r["axes.a2.actuator.bore"],
        ["accumulator.volume"] = r["accumulator.volume"] })
      local run = hyd.system(q):simulate{ command = { a1 = CASE1, a2 = CASE1 }, t_end = 1, output_dt = 1e-3 }
      assert.equal(run:max("a2.x"), r.x2)
      assert.equal(run:min("pacc"), r.pmin)
      assert.equal(run:max("qsup"), r.q)
      assert.equal(run:max("a2.qsup"), r.q2)
      assert.equal(run.stats.steps, r.steps)
    end
    assert.equal("in", st:unit("x2"))
    -- a row the rules refuse fails by itself, named by its axis's path
    local bad = hyd.sweep{ params = p, vary = { ["axes.a2.actuator.rod"] = { 1, 2.5 } }, command = { a1 = CASE1 },
      t_end = 0.1, outputs = { x = "max:a1.x" } }
    assert.equal("ok", bad.rows[1].status)
    assert.truthy(bad.rows[2].message:find("axes.a2.actuator.rod = 2.5", 1, true))
    local mc = hyd.montecarlo{ params = p, samples = 3, draw = { ["axes.a1.actuator.coulomb"] = hyd.dist.uniform(40, 60) },
      command = { a1 = CASE1 }, t_end = 0.5, outputs = { x = "max:a1.x" } }
    assert.equal(3, #mc)
    for _, r in ipairs(mc.rows) do assert.equal("ok", r.status) end
    local function refused(frag, o)
      o.params, o.t_end = p, 0.1
      o.vary = o.vary or { ["axes.a2.actuator.bore"] = { 1.5 } }
      helpers.raises(frag, hyd.sweep, o)
    end
    refused("column 'x' is each axis's", { command = { a1 = CASE1 }, outputs = { x = "max:x" } })
    refused("pacc is the supply's", { command = { a1 = CASE1 }, outputs = { x = "max:a1.pacc" } })
    refused("unknown column \"a3.x\"", { command = { a1 = CASE1 }, outputs = { x = "max:a3.x" } })
    refused("unknown axis 'b1'; did you mean a1?", { command = { b1 = CASE1 }, outputs = { x = "max:a1.x" } })
    refused("a system of 2 axes takes a table by axis name", { command = CASE1, outputs = { x = "max:a1.x" } })
  end)

  it("a study runs per-axis controllers and loads exactly as sys:simulate runs them", function()
    local pid, ref = hyd.controller.pid{ kp = 2, ki = 0.5 }, 0.5 + 6 * S.step(0.1)
    local function same(o, outputs, vary)
      local study = { params = p, vary = vary, t_end = 0.6, output_dt = 1e-3, workers = 2, outputs = outputs }
      local sim = { t_end = 0.6, output_dt = 1e-3 }
      for k, v in pairs(o) do study[k], sim[k] = v, v end
      local st = hyd.sweep(study)
      local path = next(vary)
      for _, r in ipairs(st.rows) do
        assert.equal("ok", r.status, r.message)
        local run = hyd.system(hyd.merge(p, { [path] = r[path] })):simulate(sim)
        for name, spec in pairs(outputs) do
          local op, col = spec:match("^(%a+):(.+)$")
          assert.equal(run[op](run, col), r[name])
        end
      end
      return st
    end
    -- a1 on its PID, a2 on a command; the rows differ (a2's bore moves the supply)
    local st = same({ controller = { a1 = pid }, reference = { a1 = ref }, command = { a2 = CASE1 } },
      { x1 = "max:a1.x", u1 = "max:a1.u", r1 = "max:a1.ref", x2 = "max:a2.x", p = "min:pacc" },
      { ["axes.a2.actuator.bore"] = { 1.5, 2.5 } })
    assert.is_true(st.rows[1].p ~= st.rows[2].p)
    assert.is_nil(st.note)   -- the PID ran on the workers
    -- a per-axis load, a signal on one axis and a number on the other
    local lf = same({ command = { a1 = CASE1, a2 = CASE1 }, load_force = { a1 = 500 * S.step(0.3), a2 = -300 } },
      { x1 = "max:a1.x", x2 = "max:a2.x", pc = "max:a2.pcap" }, { ["axes.a1.actuator.coulomb"] = { 40, 60 } })
    local free = hyd.system(p):simulate{ command = { a1 = CASE1, a2 = CASE1 }, t_end = 0.6, output_dt = 1e-3 }
    assert.is_true(math.abs(free:max("a2.pcap") - lf.rows[1].pc) > 1)   -- the load did act
    -- a Lua function runs on the calling thread only, with the same values
    local lst = same({ command = { a1 = function(t) return t < 0.3 and 0.2 or 0 end } },
      { x1 = "max:a1.x" }, { ["axes.a1.actuator.coulomb"] = { 40, 60 } })
    assert.truthy(lst.note:find("calling thread", 1, true))
    local mc = hyd.montecarlo{ params = p, samples = 2, draw = { ["axes.a1.actuator.coulomb"] = hyd.dist.uniform(40, 60) },
      controller = { a1 = pid }, reference = { a1 = ref }, load_force = { a2 = 200 }, command = { a2 = CASE1 },
      t_end = 0.3, outputs = { x = "max:a1.x" } }
    for _, r in ipairs(mc.rows) do assert.equal("ok", r.status) end
    local function refused(frag, o)
      o.params, o.t_end = p, 0.1
      o.vary = o.vary or { ["axes.a2.actuator.bore"] = { 1.5 } }
      o.outputs = { x = "max:a1.x" }
      helpers.raises(frag, hyd.sweep, o)
    end
    -- hyd.fit runs on core.sweep: a closed-loop axis with a loaded neighbour fits too
    local function set(c) return hyd.merge(P, { axes = { { name = "a1", actuator = { coulomb = c } }, { name = "a2" } } }) end
    local inputs = { controller = { a1 = pid }, reference = { a1 = ref }, command = { a2 = CASE1 }, load_force = { a2 = 100 } }
    local data = hyd.system(set(62)):simulate{ controller = inputs.controller, reference = inputs.reference,
      command = inputs.command, load_force = inputs.load_force, t_end = 0.5, output_dt = 2e-3 }
    local fo = { params = set(45), data = data, progress = false, match = { ["a1.x"] = 100, ["a2.x"] = 100 },
      estimate = { ["axes.a1.actuator.coulomb"] = { 10, 74 } } }
    for k, v in pairs(inputs) do fo[k] = v end
    local f = hyd.fit(fo)
    assert.equal("ok", f.status)
    assert.is.near(62, f.estimates["axes.a1.actuator.coulomb"], 1e-3 * 62)
    refused("hyd.sweep: controller: unknown axis 'b1'; did you mean a1?",
      { controller = { b1 = pid }, reference = { b1 = ref } })
    refused("hyd.sweep: reference: unknown axis 'b1'; did you mean a1?",
      { controller = { a1 = pid }, reference = { a1 = ref, b1 = ref } })
    refused("hyd.sweep: load_force: unknown axis 'b1'; did you mean a1?",
      { command = { a1 = CASE1 }, load_force = { b1 = 1 } })
    refused("controller.a1 needs reference.a1", { controller = { a1 = pid }, command = { a2 = CASE1 } })
    -- a gain of one axis's PID is that axis's path (varied: axes_gains_spec)
    refused("\"controller.kp\": a set with axes has a controller per axis: its gains are "
      .. "axes.<axis>.controller.kp (axes: a1, a2)", { controller = { a1 = pid }, reference = { a1 = ref },
      vary = { ["controller.kp"] = { 1, 2 } } })
  end)

  it("hyd.fit estimates per-axis and shared parameters from noise-free data, by sensitivities and by differences", function()
    local function set(coulomb, bulk, flow)
      return hyd.merge(P, { fluid = { bulk_modulus = bulk }, axes = {
        { name = "a", valve = { rated_flow = flow } },
        { name = "b", actuator = { bore = 2.5, rod = 1.25, coulomb = coulomb } } } })
    end
    local cmd = { a = 0.3 * (S.step(0.1) - S.step(0.4)), b = -0.2 * (S.step(0.15) - S.step(0.45)) }
    local truth = { ["axes.b.actuator.coulomb"] = 62, ["fluid.bulk_modulus"] = 140000,
      ["axes.a.valve.rated_flow"] = 36 }
    local data = hyd.system(set(62, 140000, 36)):simulate{ command = cmd, t_end = 0.6, output_dt = 2e-3,
      solver = { rtol = 1e-9 } }
    local o = { params = set(40, 100000, 30), data = data, progress = false,
      match = { ["a.x"] = 100, ["b.x"] = 100, ["a.pcap"] = 0.01, pacc = 0.01 },
      estimate = { ["axes.b.actuator.coulomb"] = { 10, 74 }, ["fluid.bulk_modulus"] = { 5e4, 3e5 },
        ["axes.a.valve.rated_flow"] = { 20, 60 } } }
    -- the default Jacobian: CVODES's sensitivities of the set with axes (one run)
    local f = hyd.fit(o)
    assert.equal("ok", f.status)
    assert.equal("sensitivity", f.jacobian)
    assert.is_nil(f.jacobian_note)
    for path, v in pairs(truth) do assert.is.near(v, f.estimates[path], 1e-6 * v) end
    assert.is_true(f.rms["b.x"] < 1e-6 * data:max("b.x"))
    o.jacobian = "fd"
    local g = hyd.fit(o)
    assert.equal("ok", g.status)
    assert.equal("fd", g.jacobian)
    for path, v in pairs(truth) do assert.is.near(v, g.estimates[path], 1e-6 * v) end
    o.jacobian = nil
    -- channels: "<axis>.<column>", shared ones plain
    local function bad(frag, match)
      o.match = match
      helpers.raises(frag, hyd.fit, o)
    end
    bad("match: unknown column \"x\"", { x = 1 })
    bad("match: unknown column \"c.x\"", { ["c.x"] = 1 })
    bad("match: unknown column \"a.pacc\"", { ["a.pacc"] = 1 })
  end)

end)

describe("a closed loop on a system with axes", function()
  it("runs each axis's controller on its reference, the others on their commands", function()
    local sys = hyd.system(n_axes(P, 2))
    local pid, ref = hyd.controller.pid{ kp = 2, ki = 0.5 }, 0.5 + 6 * S.step(0.1)
    local single = hyd.system(P):simulate{ controller = pid, reference = ref, t_end = 1.5, output_dt = 1e-3 }
    -- a2 idle: a1 is the single axis's loop, exactly (a2's valve shut draws no oil)
    local run = sys:simulate{ controller = { a1 = pid }, reference = { a1 = ref }, t_end = 1.5, output_dt = 1e-3 }
    assert.equal("ok", run.status)
    local x, x1, u, u1 = run:get("a1.x"), single:get("x"), run:get("a1.u"), single:get("u")
    for i = 1, #x1 do
      assert.is.near(x1[i], x[i], 1e-9)
      assert.is.near(u1[i], u[i], 1e-9)
    end
    assert.equal(single:at(1.5, "ref"), run:at(1.5, "a1.ref"))
    -- a2 stepped open loop meanwhile: it moves, and a1's loop, on the supply a2 draws
    -- down, runs differently but still follows
    run = sys:simulate{ controller = { a1 = pid }, reference = { a1 = ref }, command = { a2 = CASE1 },
      t_end = 1.5, output_dt = 1e-3 }
    assert.is_true(run:max("a2.x") > 5)
    assert.is_true(math.abs(single:at(1.5, "x") - run:at(1.5, "a1.x")) > 1e-3)
    assert.is.near(6.5, run:at(1.5, "a1.x"), 0.3)
    helpers.raises("controller.a2 needs reference.a2", sys.simulate, sys,
      { controller = { a2 = hyd.controller.pid{ kp = 1 } } })
    helpers.raises("reference.a1 needs controller.a1", sys.simulate, sys, { reference = { a1 = 1 } })
    helpers.raises("not both", sys.simulate, sys,
      { controller = { a1 = hyd.controller.pid{ kp = 1 } }, reference = { a1 = 1 }, command = { a1 = 0.1 } })
    helpers.raises("simulate: controller: unknown axis 'b1'", sys.simulate, sys,
      { controller = { b1 = hyd.controller.pid{ kp = 1 } }, reference = { a1 = 1 } })
  end)
end)
