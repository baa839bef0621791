-- sensitivity_spec.lua: sys:sensitivity (src/sim/sens.c, src/lua/l_sens.c; issue 16).
-- Forward sensitivities from CVODES against central finite differences computed by
-- hyd.sweep on its thread pool, for the paper's cases 1 and 2 (stick/slip, the
-- valve's deadband, limited pressures, reversals): within 1e-4 of the sensitivity's
-- size where the trajectory is smooth (between events, every earlier jump carried
-- along), and within the finite differences' own accuracy (two steps compared)
-- across events. Then units, the run's other columns, and refusals by name.
local hyd = require "hyd"
local helpers = require "helpers"

local cases = hyd.presets.tm101644_cases()
local base = hyd.presets.tm101644()
local COLS = { "x", "xdot", "pcap", "prod" }
local SOLVER = { rtol = 1e-10 }
local DT, GRID = 1e-3, 5e-3

-- Sample times on a GRID spacing (exact samples of both runs: no interpolation).
local function grid(t_end)
  local ts = {}
  for k = 1, math.floor(t_end / GRID + 0.5) do ts[#ts + 1] = k * GRID end
  return ts
end

-- Central differences of every column in COLS at times ts, relative step rel, from
-- one hyd.sweep of the two perturbed systems (rows 1: v - h, 2: v + h).
local function central(path, rel, case, t_end, ts)
  local s, k = path:match("^(.-)%.(.+)$")
  local v = base[s][k]
  local h = rel * math.abs(v)
  local outputs = {}
  for i, t in ipairs(ts) do
    for _, c in ipairs(COLS) do outputs[c .. "_" .. i] = "at:" .. t .. ":" .. c end
  end
  local st = hyd.sweep{ params = base, vary = { { path, { v - h, v + h } } }, command = case.command,
    t_end = t_end, output_dt = DT, solver = SOLVER, outputs = outputs, progress = false }
  assert.are.equal(0, st.failed)
  return function(c, i) return (st.rows[2][c .. "_" .. i] - st.rows[1][c .. "_" .. i]) / (2 * h) end
end

-- Windows where case n's trajectory is smooth: between its events and the
-- command's corners (the event lists of docs/MODEL.md sections 5.5 and 12).
local SMOOTH = {
  { { 0.25, 0.69 }, { 1.2, 1.5 } },                                   -- case 1, t_end 1.5
  { { 0.23, 0.395 }, { 0.405, 0.595 }, { 0.605, 0.79 }, { 0.92, 1.0 } },  -- case 2
}
local function smooth(n, t)
  for _, w in ipairs(SMOOTH[n]) do
    if t >= w[1] and t <= w[2] then return true end
  end
  return false
end

-- (actuator.stick_force moves case 1's x by 7e-8 in per lbf, below what differences of
-- runs at rtol 1e-10 resolve: it has its own stick/slip test below)
local PARAMS = { "fluid.bulk_modulus", "actuator.coulomb", "valve.rated_flow",
  "valve.deadband", "actuator.weight_load", "valve.bandwidth_hz" }

describe("sys:sensitivity", function()
  for n = 1, 2 do
    local case = cases[n]
    local t_end = n == 1 and 1.5 or case.t_end     -- case 1 on to the last stick (1.185 s)
    it(case.name .. ": against central differences (hyd.sweep), smooth and across events", function()
      local ts = grid(t_end)
      local run = hyd.system(base):sensitivity{ command = case.command, t_end = t_end,
        output_dt = DT, solver = SOLVER, params = PARAMS, columns = COLS }
      assert.are.equal("ok", run.status)
      assert.are.equal(0, run.sensitivity.nondiff)
      assert.is_true(run.sensitivity.jumps >= run.stats.events)
      local checked_smooth, checked_events = 0, 0
      for _, path in ipairs(PARAMS) do
        local f1, f2 = central(path, 1e-4, case, t_end, ts), central(path, 2.5e-5, case, t_end, ts)
        for _, c in ipairs(COLS) do
          -- "relative": to the sensitivity's size over the run (it crosses zero)
          local size = 0
          for i in ipairs(ts) do size = math.max(size, math.abs(f1(c, i))) end
          for i, t in ipairs(ts) do
            local s = run:at(t, "d(" .. c .. ")/d(" .. path .. ")")
            local fd, acc = f1(c, i), math.abs(f1(c, i) - f2(c, i))
            local what = ("%s d(%s)/d(%s) at t = %g: %.9g vs FD %.9g (FD accuracy %.2g)")
              :format(case.name, c, path, t, s, fd, acc)
            if smooth(n, t) then
              assert(math.abs(s - fd) <= 1e-4 * size, what)
              checked_smooth = checked_smooth + 1
            else
              -- across events the differences are as good as their two steps agree
              assert(math.abs(s - fd) <= 1e-4 * size + 3 * acc, what)
              checked_events = checked_events + 1
            end
          end
        end
      end
      assert.is_true(checked_smooth > 1000 and checked_events > 1000)
    end)
  end

  it("stick/slip under a rising load: the switching times move with FSTK and FCOL", function()
    -- horizontal, valve shut, load_force 200 lbf/s from 0.1 s: the piston breaks free at
    -- |FTOTL| = FSTK (nothing moves before: only the load's rise crosses the root, so
    -- dtau/dp needs g's time derivative), slides, sticks, three times
    local p = hyd.merge(base, { actuator = { angle_deg = 0 } })
    local o = { command = 0, load_force = 200 * hyd.signal.ramp(0.1), t_end = 1.0, output_dt = DT,
      solver = SOLVER }
    local so = { params = { "actuator.stick_force", "actuator.coulomb" }, columns = COLS }
    for k, v in pairs(o) do so[k] = v end
    local run = hyd.system(p):sensitivity(so)
    assert.are.equal(6, run.stats.events)
    assert.are.equal(0, run.sensitivity.nondiff)
    local ts = grid(1.0)
    for _, path in ipairs(so.params) do
      local s, k = path:match("^(.-)%.(.+)$")
      local function fd(rel)
        local h = rel * p[s][k]
        local rp = hyd.system(hyd.merge(p, { [s] = { [k] = p[s][k] + h } })):simulate(o)
        local rm = hyd.system(hyd.merge(p, { [s] = { [k] = p[s][k] - h } })):simulate(o)
        return function(c, t) return (rp:at(t, c) - rm:at(t, c)) / (2 * h) end,
          function(t) return rp:at(t, "stuck") ~= rm:at(t, "stuck") end
      end
      local f1, straddles = fd(1e-4)
      local f2 = fd(2.5e-5)
      for _, c in ipairs(COLS) do
        local size = 0
        for _, t in ipairs(ts) do size = math.max(size, math.abs(f1(c, t))) end
        for _, t in ipairs(ts) do
          local sv, d = run:at(t, "d(" .. c .. ")/d(" .. path .. ")"), f1(c, t)
          -- (a sample at an event itself: one perturbed run is past it, the other not)
          if not straddles(t) then assert(math.abs(sv - d) <= 1e-4 * size + 3 * math.abs(d - f2(c, t)),
            ("d(%s)/d(%s) at %g: %.9g vs FD %.9g"):format(c, path, t, sv, d)) end
        end
      end
      -- each slide moves x by a step that grows with FSTK - FCOL: a staircase
      assert.is_true(math.abs(run:at(1.0, "d(x)/d(" .. path .. ")")) > 2.5 * math.abs(run:at(0.6, "d(x)/d(" .. path .. ")")))
    end
  end)

  it("a state's sensitivity is its own column; others are differences of the outputs", function()
    local case = cases[1]
    local run = hyd.system(base):sensitivity{ command = case.command, t_end = 1, output_dt = DT,
      solver = SOLVER, params = { "valve.rated_flow" }, columns = { "x", "xdot", "qcap", "xddot", "pacc" } }
    local acap = hyd.system(base):derived().acap
    -- qcap = ACAP xdot (eq. 6): its sensitivity is ACAP d(xdot)/dp
    for _, t in ipairs{ 0.3, 0.5, 0.8 } do
      assert.is.rel_near(acap * run:at(t, "d(xdot)/d(valve.rated_flow)"),
        run:at(t, "d(qcap)/d(valve.rated_flow)"), 1e-6)
    end
    -- xddot is the derivative of xdot: its sensitivity is the derivative of xdot's
    local T, S, A = run:get("t"), run:get("d(xdot)/d(valve.rated_flow)"), run:get("d(xddot)/d(valve.rated_flow)")
    for i = 301, 601, 100 do
      local slope = (S[i + 1] - S[i - 1]) / (T[i + 1] - T[i - 1])
      assert.is_true(math.abs(slope - A[i]) <= 2e-3 * math.abs(A[i]) + 1e-3)
    end
    assert.are.equal("in/gpm", run:unit("d(x)/d(valve.rated_flow)"))
    assert.are.equal("(in/s^2)/gpm", run:unit("d(xddot)/d(valve.rated_flow)"))
  end)

  it("keeps the run's columns (to the tolerance of sys:simulate) and its methods", function()
    local case = cases[1]
    local run = hyd.system(base):sensitivity{ command = case.command, t_end = 1, output_dt = DT,
      solver = SOLVER, params = { "fluid.bulk_modulus" } }
    local sim = hyd.system(base):simulate{ command = case.command, t_end = 1, output_dt = DT, solver = SOLVER }
    assert.are.equal(#sim, #run)
    for _, t in ipairs{ 0.3, 0.7, 1.0 } do
      assert.is.near(sim:at(t, "x"), run:at(t, "x"), 1e-7)
    end
    -- default columns: the system's states
    local names = {}
    for _, c in ipairs(run:columns()) do names[c] = true end
    for _, st in ipairs(hyd.states) do
      -- (a segmented line's states, supply_p1 ..., are not this system's either)
      if st.name ~= "yvdot" and st.name ~= "pnode" and st.name ~= "pdisp"
          and not st.name:match("^%a+_[pq]%d+$") then
        assert.is_true(names["d(" .. st.name .. ")/d(fluid.bulk_modulus)"], st.name)
      end
    end
    assert.is_nil(names["d(yvdot)/d(fluid.bulk_modulus)"])   -- not a state of this system
    assert.are.same({ "fluid.bulk_modulus" }, run.sensitivity.params)
    local dir = helpers.tmpdir()
    assert.is_true(run:write_csv(dir .. "/s.csv", { "t", "x", "d(x)/d(fluid.bulk_modulus)" }))
    local f = assert(io.open(dir .. "/s.csv"))
    assert.are.equal("t [s],x [in],d(x)/d(fluid.bulk_modulus) [in/psi]", f:read("l"))
    f:close()
    local sl = run:slice(0.5, 0.6)
    assert.are.equal(run:at(0.55, "d(x)/d(fluid.bulk_modulus)"), sl:at(0.55, "d(x)/d(fluid.bulk_modulus)"))
  end)

  it("an SI system's sensitivities are the in-lbf ones in SI units", function()
    local case = cases[1]
    local opts = { command = case.command, t_end = 0.5, output_dt = DT, solver = SOLVER,
      params = { "fluid.bulk_modulus", "valve.rated_flow" }, columns = { "x", "pcap" } }
    local ip = hyd.system(base):sensitivity(opts)
    local si = hyd.system(hyd.presets.tm101644{ units = "si" }):sensitivity(opts)
    local f = hyd.core.si_factors
    local gpm = base.constants.in3s_per_gpm * f.m3_per_in3   -- m^3/s per gpm, the set's gallon
    assert.are.equal("m/Pa", si:unit("d(x)/d(fluid.bulk_modulus)"))
    assert.are.equal("Pa/(m^3/s)", si:unit("d(pcap)/d(valve.rated_flow)"))
    for _, t in ipairs{ 0.3, 0.45 } do
      assert.is.rel_near(ip:at(t, "d(x)/d(fluid.bulk_modulus)") * f.m_per_in / f.pa_per_psi,
        si:at(t, "d(x)/d(fluid.bulk_modulus)"), 1e-6)
      assert.is.rel_near(ip:at(t, "d(pcap)/d(valve.rated_flow)") * f.pa_per_psi / gpm,
        si:at(t, "d(pcap)/d(valve.rated_flow)"), 1e-6)
    end
  end)

  it("refuses bad input by name", function()
    local sys = hyd.system(base)
    local function opts(extra)
      local o = { command = cases[1].command, t_end = 0.3, params = { "fluid.bulk_modulus" } }
      for k, v in pairs(extra) do o[k] = v end
      return o
    end
    helpers.raises("unknown parameter 'fluid.bulk_modulu'; did you mean fluid.bulk_modulus?",
      sys.sensitivity, sys, opts{ params = { "fluid.bulk_modulu" } })
    helpers.raises("params[1] = \"actuator.end_stop\" not a continuous parameter",
      sys.sensitivity, sys, opts{ params = { "actuator.end_stop" } })
    helpers.raises("params[2] = \"valve.order\" not a continuous parameter",
      sys.sensitivity, sys, opts{ params = { "fluid.bulk_modulus", "valve.order" } })
    helpers.raises("params[1] = \"valve.rate_limit\" is 0, which switches it off",
      sys.sensitivity, sys, opts{ params = { "valve.rate_limit" } })
    helpers.raises("is params[1] again", sys.sensitivity, sys,
      opts{ params = { "valve.bandwidth_hz", "valve.tau" } })
    helpers.raises("params[1] must be a parameter path (a string), got number",
      sys.sensitivity, sys, opts{ params = { 3 } })
    helpers.raises("params must list 1 to", sys.sensitivity, sys, opts{ params = {} })
    helpers.raises("solver.method = \"rk4\": expected \"bdf\" or \"adams\"",
      sys.sensitivity, sys, opts{ solver = { method = "rk4", dt = 1e-4 } })
    helpers.raises("solver.method = \"erk\": expected \"bdf\" or \"adams\"",
      sys.sensitivity, sys, opts{ solver = { method = "erk" } })
    helpers.raises("solver.method = \"erk\": expected \"bdf\" or \"adams\"",
      sys.sensitivity, sys, opts{ solver = { method = "erk" } })
    helpers.raises("unknown column 'zz'", sys.sensitivity, sys, opts{ columns = { "zz" } })
    helpers.raises("columns[1] = 't' is the time", sys.sensitivity, sys, opts{ columns = { "t" } })
    helpers.raises("columns[1] = 'stuck' is a discrete flag", sys.sensitivity, sys,
      opts{ columns = { "stuck" } })
    helpers.raises("sensitivity: unknown option 'outputdt'; did you mean output_dt?",
      sys.sensitivity, sys, opts{ outputdt = 1e-3 })
    -- (a closed loop: sensitivity_closed_spec.lua)
    helpers.raises("command is required", sys.sensitivity, sys, { t_end = 0.3, params = { "fluid.bulk_modulus" } })
  end)
end)

describe("hyd.sensitivity.jacobian (for hyd.fit)", function()
  local case = cases[1]
  local names = { "fluid.bulk_modulus", "actuator.coulomb" }
  local times = { 0.3, 0.5, 0.8 }

  it("gives the run's values and sensitivities at the times, column-major", function()
    local x = { 1.2e5, 40 }
    local J = hyd.sensitivity.jacobian{ params = base, paths = names, x = x, command = case.command,
      t_end = 1, output_dt = DT, solver = SOLVER, times = times, columns = { "x", "pcap" } }
    assert.are.equal("ok", J.status)
    assert.are.equal(6, #J.y)
    assert.are.same({ column = "pcap", t = 0.3 }, J.rows[4])
    -- the values are those of the system with x put in, run by sys:sensitivity
    local p = hyd.merge(base, { fluid = { bulk_modulus = 1.2e5 }, actuator = { coulomb = 40 } })
    local run = hyd.system(p):sensitivity{ command = case.command, t_end = 1, output_dt = DT,
      solver = SOLVER, params = names, columns = { "x", "pcap" } }
    for k, row in ipairs(J.rows) do
      assert.are.equal(run:at(row.t, row.column), J.y[k])
      for j, name in ipairs(names) do
        assert.are.equal(run:at(row.t, "d(" .. row.column .. ")/d(" .. name .. ")"), J.jac[k][j])
        assert.are.equal(J.jac[k][j], J.cols[j][k])
      end
    end
    -- and they are derivatives: a small step in x moves y by jac * dx
    local dx = 1e-3 * x[1]
    local J2 = hyd.sensitivity.jacobian{ params = base, paths = names, x = { x[1] + dx, x[2] },
      command = case.command, t_end = 1, output_dt = DT, solver = SOLVER, times = times, columns = { "x", "pcap" } }
    for k = 1, #J.y do
      local pred = J.y[k] + J.jac[k][1] * dx
      assert(math.abs(J2.y[k] - pred) <= 1e-2 * math.abs(J2.y[k] - J.y[k]) + 1e-9 * math.abs(J.y[k]),
        ("row %d: %.12g vs predicted %.12g"):format(k, J2.y[k], pred))
    end
  end)

  it("refuses bad input by name", function()
    local o = { params = base, paths = names, command = case.command, times = times, columns = { "x" } }
    local function with(k, v) return helpers.with(o, k, v) end
    local J = hyd.sensitivity.jacobian
    helpers.raises("unknown option 'time'", J, with("time", 1))
    helpers.raises("x must list one value per path (2)", J, with("x", { 1 }))
    helpers.raises("unknown parameter \"fluid.bulk\"", J, with("paths", { "fluid.bulk" }))
    helpers.raises("\"controller.kp\" is a controller gain: it needs a closed loop", J,
      with("paths", { "controller.kp" }))
    helpers.raises("times reach 0.8 s, past t_end = 0.5 s", J, with("t_end", 0.5))
    helpers.raises("columns must be a non-empty list", J, with("columns", {}))
  end)
end)
