-- sensitivity_axes_spec.lua: sys:sensitivity of a system with several axes on one
-- supply (src/sim/sens.c through the hyd_sys_* maps, src/lua/l_sens.c). Parameters
-- by path as the studies name them (axes.<axis>.<section>.<key> per axis, the
-- supply's sections plain), columns per axis as a run's (big.x, pacc). Checked
-- against central differences of runs with axes (hyd.sweep of the perturbed sets):
-- on the paper's accumulator a per-axis parameter moves both axes through the
-- supply's pressure, on an ideal supply only its own axis, exactly; N identical
-- axes give the single-axis sensitivity for each axis's own parameter.
local hyd = require "hyd"
local helpers = require "helpers"
local paths = require "hyd.paths"
local S = hyd.signal

local P = hyd.presets.tm101644()
local CASE1 = 0.3 * (S.step(0.2) - S.step(0.7))
local CMD2 = 0.25 * (S.step(0.35) - S.step(0.8))
local T, DT, GRID = 1.0, 1e-3, 5e-3
local SOLVER = { rtol = 1e-10 }
local COLS = { "big.x", "small.x", "big.pcap", "small.pcap", "big.xdot", "small.xdot", "pacc" }

-- the paper's axis and a smaller one, on the supply of kind `supply`
local function two(supply)
  return hyd.merge(P, { supply = { kind = supply }, axes = { big = {},
    small = { actuator = { bore = 1.5, rod = 0.75, weight_load = 800 } } } })
end
local CMD = { big = CASE1, small = CMD2 }

local TS = {}
for k = 1, math.floor(T / GRID + 0.5) do TS[k] = k * GRID end

-- Central differences of COLS at TS for the path of set p, relative step rel: one
-- hyd.sweep of the two perturbed sets (rows 1: v - h, 2: v + h).
local function central(p, path, rel)
  local v = paths.get_param(p, path)
  local h = rel * math.abs(v)
  local outputs = {}
  for i, t in ipairs(TS) do
    for _, c in ipairs(COLS) do outputs[c .. "_" .. i] = "at:" .. t .. ":" .. c end
  end
  local st = hyd.sweep{ params = p, vary = { { path, { v - h, v + h } } }, command = CMD, t_end = T,
    output_dt = DT, solver = SOLVER, outputs = outputs, progress = false }
  assert.are.equal(0, st.failed)
  return function(c, i) return (st.rows[2][c .. "_" .. i] - st.rows[1][c .. "_" .. i]) / (2 * h) end
end

-- The largest |value| of d(c)/d(path) over the run's samples.
local function size_of(run, c, path)
  local m = 0
  for _, v in ipairs(run:get("d(" .. c .. ")/d(" .. path .. ")")) do m = math.max(m, math.abs(v)) end
  return m
end

describe("sys:sensitivity of a system with axes", function()
  it("agrees with central differences on one accumulator, per-axis and shared parameters", function()
    -- Within 1e-4 of the sensitivity's size over the run (as sensitivity_spec: the
    -- differences at relative steps 1e-4 and 2.5e-5 of runs at rtol 1e-10 agree to
    -- ~1e-6 of it between events), plus three times the differences' own accuracy
    -- (the two steps' gap) at the few samples next to an event of one axis, where a
    -- perturbed run is past it and the other not. Measured: at most 6e-7 of the size
    -- for an axis's own parameter and the shared ones, 2.4e-5 for the other axis's
    -- (reached through the supply only), none needing the accuracy term.
    local p = two("accumulator")
    local params = { "axes.small.valve.rated_flow", "axes.big.actuator.coulomb",
      "accumulator.precharge", "fluid.bulk_modulus" }
    local run = hyd.system(p):sensitivity{ command = CMD, t_end = T, output_dt = DT, solver = SOLVER,
      params = params, columns = COLS }
    assert.are.equal("ok", run.status)
    assert.is_true(run.stats.events > 0 and run.sensitivity.jumps >= run.stats.events)
    local checked, loose = 0, 0
    for _, path in ipairs(params) do
      local f1, f2 = central(p, path, 1e-4), central(p, path, 2.5e-5)
      for _, c in ipairs(COLS) do
        local size = 0
        for i in ipairs(TS) do size = math.max(size, math.abs(f1(c, i))) end
        for i, t in ipairs(TS) do
          local s, fd, acc = run:at(t, "d(" .. c .. ")/d(" .. path .. ")"), f1(c, i), math.abs(f1(c, i) - f2(c, i))
          assert(math.abs(s - fd) <= 1e-4 * size + 3 * acc,
            ("d(%s)/d(%s) at t = %g: %.9g vs FD %.9g (FD accuracy %.2g)"):format(c, path, t, s, fd, acc))
          if math.abs(s - fd) > 1e-4 * size then loose = loose + 1 end
          checked = checked + 1
        end
      end
    end
    assert.is_true(checked > 1000 and loose <= checked / 100, ("%d of %d"):format(loose, checked))
    -- the supply couples the axes: small's rated flow moves big too (by 5e-3 of its own
    -- effect, through the accumulator's pressure), big's coulomb small
    local own = size_of(run, "small.x", "axes.small.valve.rated_flow")
    assert.is_true(size_of(run, "big.x", "axes.small.valve.rated_flow") > 1e-3 * own)
    assert.is_true(size_of(run, "pacc", "axes.small.valve.rated_flow") > 0)
    assert.is_true(size_of(run, "small.pcap", "axes.big.actuator.coulomb") > 0)
  end)

  it("on an ideal supply moves only the parameter's own axis", function()
    local p = two("ideal")
    local path = "axes.small.valve.rated_flow"
    local run = hyd.system(p):sensitivity{ command = CMD, t_end = T, output_dt = DT, solver = SOLVER,
      params = { path, "axes.big.actuator.coulomb" }, columns = COLS }
    assert.are.equal("ok", run.status)
    -- exactly 0: the other axis's equations take nothing of this one's
    for _, c in ipairs { "big.x", "big.pcap", "big.xdot", "pacc" } do
      assert.are.equal(0, size_of(run, c, path), c)
    end
    for _, c in ipairs { "small.x", "small.pcap", "small.xdot", "pacc" } do
      assert.are.equal(0, size_of(run, c, "axes.big.actuator.coulomb"), c)
    end
    -- and the differences agree: small's own as above, big's at the runs' noise
    local f1, f2 = central(p, path, 1e-4), central(p, path, 2.5e-5)
    local own = 0
    for i in ipairs(TS) do own = math.max(own, math.abs(f1("small.x", i))) end
    assert.is_true(own > 0)
    for i, t in ipairs(TS) do
      local s, fd = run:at(t, "d(small.x)/d(" .. path .. ")"), f1("small.x", i)
      assert(math.abs(s - fd) <= 1e-4 * own + 3 * math.abs(fd - f2("small.x", i)),
        ("d(small.x) at %g: %.9g vs FD %.9g"):format(t, s, fd))
      assert(math.abs(f1("big.x", i)) <= 1e-6 * own, ("FD of big.x at %g: %.3g"):format(t, f1("big.x", i)))
    end
  end)

  it("N identical axes give the single-axis sensitivity for each axis's own parameter", function()
    -- each axis is held to its one-axis tolerance (the largest of the axes' norms),
    -- with its one-axis Jacobian columns, and its events are differentiated on their
    -- own: the one-axis numbers to rounding (bit for bit today)
    local ideal = hyd.merge(P, { supply = { kind = "ideal" } })
    local single = hyd.system(ideal):sensitivity{ command = CASE1, t_end = T, output_dt = DT,
      params = { "valve.rated_flow", "fluid.bulk_modulus" }, columns = { "x", "pcap" } }
    local s_own, s_bulk = single:get("d(x)/d(valve.rated_flow)"), single:get("d(pcap)/d(fluid.bulk_modulus)")
    local size = 0
    for _, v in ipairs(s_own) do size = math.max(size, math.abs(v)) end
    for _, n in ipairs { 1, 2, 6 } do
      local list, cmd, params, cols = {}, {}, { "fluid.bulk_modulus" }, {}
      for k = 1, n do
        local a = "a" .. k
        list[k], cmd[a] = { name = a }, CASE1
        params[#params + 1] = "axes." .. a .. ".valve.rated_flow"
        cols[#cols + 1], cols[#cols + 2] = a .. ".x", a .. ".pcap"
      end
      local run = hyd.system(hyd.merge(ideal, { axes = list })):sensitivity{ command = cmd, t_end = T,
        output_dt = DT, params = params, columns = cols }
      assert.are.equal(single.stats.steps, run.stats.steps)
      for k = 1, n do
        local a = "a" .. k
        assert.is_true(helpers.maxdiff(run, single, "t") == 0)
        local own = run:get("d(" .. a .. ".x)/d(axes." .. a .. ".valve.rated_flow)")
        local bulk = run:get("d(" .. a .. ".pcap)/d(fluid.bulk_modulus)")
        local d_own, d_bulk = 0, 0
        for i = 1, #s_own do
          d_own = math.max(d_own, math.abs(own[i] - s_own[i]))
          d_bulk = math.max(d_bulk, math.abs(bulk[i] - s_bulk[i]) / math.max(math.abs(s_bulk[i]), 1e-300))
        end
        assert(d_own <= 1e-12 * size, ("n = %d, %s: own %.3g"):format(n, a, d_own))
        assert(d_bulk <= 1e-12, ("n = %d, %s: bulk %.3g"):format(n, a, d_bulk))
        for q = 1, n do
          if q ~= k then assert.are.equal(0, size_of(run, "a" .. q .. ".x", "axes." .. a .. ".valve.rated_flow")) end
        end
      end
    end
  end)

  it("names its columns as a run with axes does, in the run's units", function()
    local sys = hyd.system(two("accumulator"))
    local run = sys:sensitivity{ command = CMD, t_end = 0.3, output_dt = DT,
      params = { "axes.big.valve.rated_flow", "fluid.bulk_modulus" } }
    assert.are.same({ "axes.big.valve.rated_flow", "fluid.bulk_modulus" }, run.sensitivity.params)
    -- by default the system's states (those with a column): each axis's, prefixed
    local states = sys:trim{ x = 8 }
    local n = 0
    for _, c in ipairs(run.sensitivity.columns) do
      assert.is_not_nil(states[c], c)
      assert.is_not_nil(run:get("d(" .. c .. ")/d(fluid.bulk_modulus)"))
      n = n + 1
    end
    assert.is_true(n > 0)
    for _, c in ipairs { "big.x", "small.x", "big.delvol" } do
      assert.truthy(table.concat(run.sensitivity.columns, " "):find(c, 1, true), c)
    end
    assert.are.equal("in/gpm", run:unit("d(big.x)/d(axes.big.valve.rated_flow)"))
    assert.are.equal("in/psi", run:unit("d(small.x)/d(fluid.bulk_modulus)"))
    -- the run's own columns too, as sys:simulate's
    assert.is_not_nil(run:get("small.pcap"))
    assert.is_not_nil(run:get("pacc"))
    -- an SI system: the same numbers in SI units
    local o = { command = CMD, t_end = 0.3, output_dt = DT, params = { "fluid.bulk_modulus",
      "axes.small.valve.rated_flow" }, columns = { "big.x", "small.pcap" } }
    local ax = { axes = { big = {}, small = {} } }
    local ip = hyd.system(hyd.merge(P, ax)):sensitivity(o)
    local si = hyd.system(hyd.units.params_to_si(hyd.merge(P, ax))):sensitivity(o)
    local f = hyd.core.si_factors
    local gpm = P.constants.in3s_per_gpm * f.m3_per_in3   -- m^3/s per gpm, the set's gallon
    assert.are.equal("m/Pa", si:unit("d(big.x)/d(fluid.bulk_modulus)"))
    assert.are.equal("Pa/(m^3/s)", si:unit("d(small.pcap)/d(axes.small.valve.rated_flow)"))
    assert.is.rel_near(ip:at(0.3, "d(big.x)/d(fluid.bulk_modulus)") * f.m_per_in / f.pa_per_psi,
      si:at(0.3, "d(big.x)/d(fluid.bulk_modulus)"), 1e-6)
    assert.is.rel_near(ip:at(0.3, "d(small.pcap)/d(axes.small.valve.rated_flow)") * f.pa_per_psi / gpm,
      si:at(0.3, "d(small.pcap)/d(axes.small.valve.rated_flow)"), 1e-6)
  end)

  it("serves hyd.sensitivity.jacobian (hyd.fit's Jacobian) for a set with axes", function()
    local p, names, x = two("accumulator"), { "axes.small.valve.rated_flow", "fluid.bulk_modulus" }, { 30, 1.2e5 }
    local o = { params = p, paths = names, x = x, command = CMD, t_end = 0.5, output_dt = DT,
      times = { 0.25, 0.5 }, columns = { "small.pcap", "pacc" } }
    local J = hyd.sensitivity.jacobian(o)
    assert.are.equal("ok", J.status)
    -- the run of the set with x put in, its rows column-major
    local run = hyd.system(paths.params(p, names, x)):sensitivity{ command = CMD, t_end = 0.5, output_dt = DT,
      params = names, columns = o.columns }
    local k = 0
    for _, c in ipairs(o.columns) do
      for _, t in ipairs(o.times) do
        k = k + 1
        assert.are.same({ column = c, t = t }, J.rows[k])
        assert.are.equal(run:at(t, c), J.y[k])
        for j, path in ipairs(names) do
          assert.are.equal(run:at(t, "d(" .. c .. ")/d(" .. path .. ")"), J.jac[k][j])
        end
      end
    end
    assert.is_true(J.jac[2][1] ~= 0 and J.jac[4][1] ~= 0)   -- at 0.5 s small.pcap and pacc both move
  end)

  it("runs on the band and sparse solvers when asked, within the tolerance of dense", function()
    -- three axes with segmented supply and cap lines (54 states): "auto" stays dense for
    -- sensitivities (the identical-axes identity above is dense's), "band" and "sparse"
    -- by name take the Jacobian's structure as sys:simulate does. At rtol 1e-7 the runs
    -- differ by their integration errors: measured 1.2e-5 of the sensitivity's size at
    -- most (band's pcap against the bulk modulus)
    local line = { length = 60, diameter = 0.5, segments = 3 }
    local list, cmd = {}, {}
    for k = 1, 3 do
      list[k] = { name = "a" .. k, piping = { supply = line, cap = line } }
      cmd["a" .. k] = (1 - 0.1 * k) * CASE1
    end
    local sys = hyd.system(hyd.merge(P, { axes = list }))
    local cols = { "a1.x", "a2.x", "a2.pcap" }
    local function run(ls)
      local r = sys:sensitivity{ command = cmd, t_end = 0.6, params = { "fluid.bulk_modulus",
        "axes.a2.valve.rated_flow" }, columns = cols, solver = { rtol = 1e-7, linear_solver = ls } }
      assert.are.equal("ok", r.status)
      return r
    end
    local dense = run("dense")
    for _, ls in ipairs { "band", "sparse" } do
      local r = run(ls)
      assert.is_true(r.stats.lin_rhs_evals > 0)   -- the coloured differences' own
      for _, c in ipairs(cols) do
        for _, path in ipairs { "fluid.bulk_modulus", "axes.a2.valve.rated_flow" } do
          local name = "d(" .. c .. ")/d(" .. path .. ")"
          local size = size_of(dense, c, path)
          for _, t in ipairs { 0.1, 0.2, 0.25, 0.3, 0.4, 0.5, 0.6 } do
            assert(math.abs(r:at(t, name) - dense:at(t, name)) <= 1e-4 * size,
              ("%s %s at %g: %.9g vs dense %.9g"):format(ls, name, t, r:at(t, name), dense:at(t, name)))
          end
        end
      end
    end
  end)

  it("takes solver.atol by entry, as a run with axes does", function()
    local sys = hyd.system(two("accumulator"))
    local o = { command = CMD, t_end = 0.5, output_dt = DT, params = { "fluid.bulk_modulus" }, columns = { "big.x" } }
    local plain = sys:sensitivity(o)
    -- one entry held tighter than rtol holds it: more steps
    o.solver = { atol = { ["small.pcap"] = 1e-12 } }
    local tight = sys:sensitivity(o)
    assert.is_true(tight.stats.steps > plain.stats.steps)
    o.solver = { atol = { ["smal.x"] = 1e-12 } }
    helpers.raises("sensitivity: solver.atol: unknown state 'smal.x'; did you mean small.x?", sys.sensitivity, sys, o)
  end)

  it("refuses bad input by name", function()
    local sys = hyd.system(two("accumulator"))
    local function opts(extra)
      local o = { command = CMD, t_end = 0.1, params = { "fluid.bulk_modulus" } }
      for k, v in pairs(extra) do o[k] = v end
      return o
    end
    local function raises(frag, extra) helpers.raises(frag, sys.sensitivity, sys, opts(extra)) end
    raises("params[1] = \"valve.rated_flow\": valve is per axis in a system with axes: name its axis, "
      .. "axes.<axis>.valve.rated_flow (axes: big, small)", { params = { "valve.rated_flow" } })
    raises("params[1]: unknown axis 'bgi'; did you mean big?", { params = { "axes.bgi.valve.rated_flow" } })
    raises("params[1] = \"axes.big.fluid.bulk_modulus\": fluid is shared by every axis (one supply): "
      .. "its path is fluid.bulk_modulus", { params = { "axes.big.fluid.bulk_modulus" } })
    raises("unknown parameter 'axes.big.valve.rated_flw'; did you mean axes.big.valve.rated_flow?",
      { params = { "axes.big.valve.rated_flw" } })
    raises("unknown parameter 'fluid.bulk_modulu'; did you mean fluid.bulk_modulus?",
      { params = { "fluid.bulk_modulu" } })
    raises("params[2] = \"axes.big.valve.rated_flow\" is params[1] again",
      { params = { "axes.big.valve.rated_flow", "axes.big.valve.rated_flow" } })
    raises("params[1] = \"axes.small.valve.rate_limit\" is 0, which switches it off",
      { params = { "axes.small.valve.rate_limit" } })
    raises("columns[1] = 'x' is per axis in a system with axes: name its axis, '<axis>.x' (axes: big, small)",
      { columns = { "x" } })
    raises("columns[1]: unknown axis 'bgi'; did you mean big?", { columns = { "bgi.x" } })
    raises("columns[1] = 'big.pacc': pacc is shared by every axis (one supply): its column is 'pacc'",
      { columns = { "big.pacc" } })
    raises("columns[1] = 'big.ycmd' is the command (an input)", { columns = { "big.ycmd" } })
    raises("sensitivity: command: unknown axis 'bgi'; did you mean big?", { command = { bgi = CASE1 } })
    raises("sensitivity: command = userdata: a system of 2 axes takes a table by axis name",
      { command = CASE1 })
    -- (a closed loop: sensitivity_closed_spec.lua)
    raises("sensitivity: controller.big: a Lua controller's law is a Lua function",
      { controller = { big = { update = function() return 0 end } }, reference = { big = 1 } })
    -- a system without axes has no per-axis paths
    local one = hyd.system(P)
    helpers.raises("unknown parameter 'axes.big.valve.rated_flow'", one.sensitivity, one,
      { command = CASE1, t_end = 0.1, params = { "axes.big.valve.rated_flow" } })
  end)
end)
