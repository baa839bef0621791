-- controller_spec.lua: closed-loop position control (hyd.controller): the PID's
-- options, sys:simulate{ reference, controller }'s rules, the loop's columns, the
-- sample instants, the PID scenario against the bounds derived below, the Lua
-- PID against the C one, errors raised inside a Lua controller, and
-- scripts/position_servo.lua end to end.
--
-- The bounds. The valve passes no flow while |yv| <= DBAND (2 % overlap), and with
-- Table I's zero piston leakage the chambers are then sealed: the piston cannot
-- move. At rest the spool sits at the command, yv = u. So:
--   * a P-dominant loop (ki = 0) rests wherever |kp e| <= DBAND and nothing drives
--     the error smaller: |e_ss| <= DBAND / kp (0.044 in at kp = 0.45 /in);
--   * with integral action no e ~= 0 is a rest point: u keeps moving at ki e until
--     the valve reopens, the trapped pressure builds until the net force passes
--     the stick force FSTK, the piston slips and sticks again. A slip releases the
--     friction drop FSTK - FCOL on the hydraulic spring K_h = B (Acap^2/Vcap +
--     Arod^2/Vrod) (5.6e4 lbf/in at 8.5 in): the mass swings to 2 (FSTK - FCOL)/K_h
--     (0.89e-3 in) and stops where |FTOTL| < FSTK. The error falls in such steps;
--     once it is below one slip the next overshoots the set point, and the loop
--     ends in a slow stick-slip limit cycle (period ~ 2 DBAND / (ki |e|)) with
--     |e| below one slip. We allow 1.25 slips (viscous damping shortens a slip,
--     the valve's flow while the piston slips lengthens it).
local hyd = require "hyd"
local helpers = require "helpers"
local S = hyd.signal
local C = hyd.controller

local params = hyd.presets.tm101644()
local sys = hyd.system(params)
local X0, X1, T_STEP = 0.5, 8.5, 0.1
local lift = X0 + (X1 - X0) * S.step(T_STEP)
local GAINS = { kp = 0.45, ki = 0.6, kd = 0.001 }      -- scripts/position_servo.lua's

local function raises(fragment, f, ...)
  local ok, err = pcall(f, ...)
  assert.is_false(ok, "expected an error matching " .. fragment)
  assert.truthy(tostring(err):find(fragment, 1, true), tostring(err))
  return err
end

local maxdiff = helpers.maxdiff

-- One stick-slip step at x = 8.5 in (see the bounds above).
local function slip_length()
  local d, a = sys:derived(), params.actuator
  local k_h = params.fluid.bulk_modulus * (d.acap ^ 2 / (d.acap * X1) + d.arod ^ 2 / (d.arod * (a.length - X1)))
  return 2 * (a.stick_force - a.coulomb) / k_h
end

describe("hyd.controller.pid", function()
  it("reads back its options with the defaults filled in", function()
    local p = C.pid{ kp = 0.5, ki = 1 }
    assert.are.equal(0.5, p.kp)
    assert.are.equal(1, p.ki)
    assert.are.equal(0, p.kd)
    assert.are.equal(1000, p.rate_hz)
    assert.are.equal(-1, p.out_min)
    assert.are.equal(1, p.out_max)
    assert.is_true(p.anti_windup)
    assert.is_nil(p.d_filter_hz)
    assert.are.equal("pid", p.kind)
    assert.truthy(tostring(p):find("hyd.PID{ kp = 0.5, ki = 1,", 1, true))
    local q = C.pid{ kp = 1, rate_hz = 250, out_min = -0.5, out_max = 0.25, anti_windup = false, d_filter_hz = 40 }
    assert.are.equal(250, q.rate_hz)
    assert.are.equal(-0.5, q.out_min)
    assert.is_false(q.anti_windup)
    assert.are.equal(40, q.d_filter_hz)
  end)

  it("is immutable, and raises on use once closed", function()
    local p = C.pid{ kp = 0.5 }
    raises("immutable", function() p.kp = 1 end)
    p:close()
    p:close()                                    -- idempotent
    assert.are.equal("hyd.PID (closed)", tostring(p))
    raises("closed controller", function() return p.kp end)
    raises("closed controller", sys.simulate, sys, { reference = 1, controller = p })
  end)

  it("rejects bad options naming the field, the value and the rule", function()
    raises("kp is required", C.pid, { ki = 1 })
    raises("unknown option 'kpp'", C.pid, { kp = 1, kpp = 2 })
    raises("kd = -1: expected a finite number >= 0", C.pid, { kp = 1, kd = -1 })
    raises("ki must be a number, got string", C.pid, { kp = 1, ki = "1" })
    raises("kp must be a finite number", C.pid, { kp = math.huge })
    raises("rate_hz = 0: expected a finite number > 0", C.pid, { kp = 1, rate_hz = 0 })
    raises("out_min < out_max", C.pid, { kp = 1, out_min = 0.5, out_max = 0.5 })
    raises("anti_windup must be a boolean", C.pid, { kp = 1, anti_windup = 1 })
    raises("d_filter_hz must be > 0", C.pid, { kp = 1, d_filter_hz = 0 })
    raises("bad argument #1", C.pid, 1)
  end)
end)

describe("sys:simulate closed loop", function()
  local pid = C.pid{ kp = 0.45 }

  it("refuses command with a controller, a controller without reference and a reference without one", function()
    raises("not both", sys.simulate, sys, { command = 0.1, reference = 1, controller = pid })
    raises("a controller needs a reference", sys.simulate, sys, { controller = pid })
    raises("reference needs a controller", sys.simulate, sys, { reference = 1 })
  end)

  it("checks a Lua controller's table", function()
    local up = function() return 0 end
    raises("unknown option 'updat'", sys.simulate, sys, { reference = 1, controller = { updat = up } })
    raises("update must be a function", sys.simulate, sys, { reference = 1, controller = {} })
    raises("init must be a function", sys.simulate, sys, { reference = 1, controller = { update = up, init = 1 } })
    raises("rate_hz must be a finite number > 0", sys.simulate, sys,
      { reference = 1, controller = { update = up, rate_hz = -5 } })
    raises("controller must be a hyd.controller.pid", sys.simulate, sys, { reference = 1, controller = 3 })
    raises("more than 1e7", sys.simulate, sys, { reference = 1, controller = { update = up, rate_hz = 1e9 } })
  end)

  it("adds the reference and the controller output as columns; ycmd is the output", function()
    local r = sys:simulate{ reference = lift, controller = pid, t_end = 0.3, output_dt = 1e-3 }
    local cols = r:columns()
    assert.are.equal("ref", cols[#cols - 1])
    assert.are.equal("u", cols[#cols])
    assert.are.equal("in", r:unit("ref"))
    assert.are.equal("-", r:unit("u"))
    assert.are.equal(X0, r:at(0.05, "ref"))
    assert.are.equal(X1, r:at(0.2, "ref"))
    assert.are.same(r:get("u"), r:get("ycmd"))
    assert.are.equal(1, r:at(0.1, "u"))          -- 8 in of error saturates the output
    assert.are.equal(301, r.stats.samples)
    assert.is_true(r.closed_loop)
    local open = sys:simulate{ command = 0.1, t_end = 0.1 }
    assert.is_false(open.closed_loop)
    -- no ref, u, nor SI's *_lpm, nor a motor's theta, omega, rpm, torque, nor the
    -- valve-port pressures of a system with a segmented line (psrvp ...)
    assert.are.equal(#hyd.columns - 2 - 4 - 4 - 4, #open:columns())
    raises("unknown column 'ref'", open.get, open, "ref")
  end)

  for _, method in ipairs { "bdf", "adams", "rk4", "erk" } do
    it("updates exactly at k / rate_hz and holds the output between samples (" .. method .. ")", function()
      local times = {}
      local ctl = { rate_hz = 200,
                    update = function(t, m) times[#times + 1] = t; return 0.5 * m.err end }
      local r = sys:simulate{ reference = lift, controller = ctl, t_end = 0.5, output_dt = 1e-3,
                              solver = { method = method } }
      assert.are.equal("ok", r.status)
      assert.are.equal(101, #times)
      for k = 0, 100 do assert.are.equal(k / 200, times[k + 1]) end
      local t, u = r:get("t"), r:get("u")
      for i = 1, #t do            -- 5 rows per sample period, the first at the sample
        local k = (i - 1) // 5
        assert.are.equal(u[k * 5 + 1], u[i], "u changed between samples at t = " .. t[i])
      end
      assert.are_not.equal(u[1], u[101])
    end)
  end

  it("passes x, xdot, pcap, prod, pacc, ftotl, ref and err to a Lua controller", function()
    local seen
    local r = sys:simulate{ reference = 2, t_end = 0.01,
      controller = { update = function(t, m, state)
        if t == 0 then seen = m; state.n = 0 end
        state.n = state.n + 1
        return 0
      end } }
    assert.are.equal(X0, seen.x)
    assert.are.equal(0, seen.xdot)
    assert.are.equal(2, seen.ref)
    assert.are.equal(2 - X0, seen.err)
    assert.is.near(r:at(0, "pcap"), seen.pcap, 1e-9)
    assert.is.near(r:at(0, "prod"), seen.prod, 1e-9)
    assert.is.near(r:at(0, "pacc"), seen.pacc, 1e-9)
    assert.is.near(r:at(0, "ftotl"), seen.ftotl, 1e-9)
  end)

  it("gives each run a fresh state table, filled by init", function()
    local inits = 0
    local ctl = { rate_hz = 100,
                  init = function(s) inits = inits + 1; assert(next(s) == nil); s.k = 0.45 end,
                  update = function(_, m, s) return s.k * m.err end }
    local a = sys:simulate{ reference = lift, controller = ctl, t_end = 0.2 }
    local b = sys:simulate{ reference = lift, controller = ctl, t_end = 0.2 }
    assert.are.equal(2, inits)
    assert.are.equal(0, maxdiff(a, b, "x"))
  end)
end)

describe("the PID position loop (scripts/position_servo.lua's)", function()
  local dband = params.valve.deadband

  for _, method in ipairs { "bdf", "adams", "rk4", "erk" } do
    it("settles within 1 % and ends below the stick-slip bound (" .. method .. ")", function()
      local r = sys:simulate{ reference = lift, controller = C.pid(GAINS), t_end = 6, output_dt = 1e-3,
                              solver = { method = method } }
      assert.are.equal("ok", r.status)
      local info = C.step_info(r, { from = X0, to = X1, t0 = T_STEP, band = 0.01 })
      assert.is_true(info.rise_time > 0.1 and info.rise_time < 0.2, "rise " .. info.rise_time)
      assert.is_true(info.overshoot < 0.02, "overshoot " .. info.overshoot)
      assert.is_truthy(info.settling_time)
      assert.is_true(info.settling_time < 1.0, "settling " .. info.settling_time)
      -- the deadband bound of a proportional loop, and the tighter one of the integrator
      assert.is_true(info.tail_error < dband / GAINS.kp)
      assert.is_true(info.tail_error < 1.25 * slip_length(),
        ("|e| = %.3g in over the last 0.5 s, one slip %.3g in"):format(info.tail_error, slip_length()))
    end)
  end

  it("without integral action rests inside the deadband bound dband/kp, stuck", function()
    local r = sys:simulate{ reference = lift, controller = C.pid{ kp = GAINS.kp, kd = GAINS.kd },
                            t_end = 3, output_dt = 1e-3 }
    local info = C.step_info(r, { from = X0, to = X1, t0 = T_STEP, tail = 1.0 })
    assert.is_true(info.settling_time < 1.0)
    assert.is_true(math.abs(info.ss_error) <= dband / GAINS.kp)
    assert.are.equal(1, r:at(2.0, "stuck"))
    assert.are.equal(r:at(2.0, "x"), r:at(3.0, "x"))            -- at rest: nothing moves it
    assert.is_true(math.abs(r:at(3.0, "u")) <= dband)           -- the valve is closed
  end)

  it("with a weak gain stops short of the set point by dband/kp, as derived", function()
    -- kp = 0.1: the loop creeps towards the edge of the deadband from below
    local r = sys:simulate{ reference = lift, controller = C.pid{ kp = 0.1 }, t_end = 3 }
    assert.is.near(dband / 0.1, X1 - r:at(3, "x"), 1e-3)
  end)

  for _, method in ipairs { "bdf", "adams", "rk4" } do
    it("the Lua PID and the C PID with the same gains give the same trace (" .. method .. ")", function()
      local opts = { kp = 0.45, ki = 0.6, kd = 0.001, d_filter_hz = 80 }
      local a = sys:simulate{ reference = lift, controller = C.pid(opts), t_end = 2, solver = { method = method } }
      local b = sys:simulate{ reference = lift, controller = C.lua_pid(opts), t_end = 2, solver = { method = method } }
      -- within the solver's tolerance on x (atol 1e-6 in); the same arithmetic in
      -- the same order gives the same samples bit for bit in practice
      assert.is_true(maxdiff(a, b, "x") <= 1e-6)
      assert.is_true(maxdiff(a, b, "u") <= 1e-6)
      assert.are.equal(a.stats.events, b.stats.events)
    end)
  end

  it("winds up without anti_windup when the output saturates", function()
    local with = sys:simulate{ reference = lift, controller = C.pid{ kp = 0.45, ki = 2 }, t_end = 1.5 }
    local without = sys:simulate{ reference = lift, controller = C.pid{ kp = 0.45, ki = 2, anti_windup = false }, t_end = 1.5 }
    assert.is_true(without:max("x") > with:max("x") + 0.05)
  end)
end)

describe("an error inside a Lua controller", function()
  it("raises from simulate with its message, traceback and the simulation time", function()
    local function faulty(t)
      if t >= 0.0505 then error("controller blew up") end
      return 0
    end
    local err = raises("controller update failed at t = 0.051 s", sys.simulate, sys,
      { reference = lift, controller = { update = faulty }, t_end = 0.2 })
    assert.truthy(err:find("controller blew up", 1, true))
    assert.truthy(err:find("stack traceback", 1, true))
    assert.truthy(err:find("controller_spec.lua", 1, true))
  end)

  it("raises init's error, and a non-number returned by update", function()
    raises("controller init failed", sys.simulate, sys, { reference = 1, t_end = 0.1,
      controller = { init = function() error("no init") end, update = function() return 0 end } })
    raises("controller update returned string at t = 0 s", sys.simulate, sys, { reference = 1, t_end = 0.1,
      controller = { update = function() return "open" end } })
    raises("returned a non-finite number at t = 0.002 s", sys.simulate, sys, { reference = 1, t_end = 0.1,
      controller = { update = function(t) return t > 0.0015 and 0 / 0 or 0 end } })
  end)

  it("raises a failing reference function with its time (rk4 too)", function()
    for _, method in ipairs { "bdf", "rk4" } do
      raises("reference function failed at t = 0.1", sys.simulate, sys,
        { reference = function(t) if t >= 0.1 then error("no ref") end return 1 end,
          controller = C.pid{ kp = 0.45 }, t_end = 0.2, solver = { method = method } })
    end
  end)

  it("leaves the system usable", function()
    pcall(sys.simulate, sys, { reference = 1, controller = { update = function() error("x") end } })
    collectgarbage()
    local r = sys:simulate{ reference = lift, controller = C.pid(GAINS), t_end = 0.2 }
    assert.are.equal("ok", r.status)
  end)
end)

describe("the solver's memory after a Lua controller's error", function()
  -- valgrind on this build's hydlua (skipped without valgrind, and for a sanitizer
  -- build, which checks the same under ASan's leak detector instead)
  local function instrumented()
    local f = io.open(helpers.HYDLUA, "rb")
    if not f then return true end
    local bin = f:read("a")
    f:close()
    return bin:find("__asan_init", 1, true) ~= nil
  end
  local has_valgrind = os.execute("command -v valgrind >/dev/null 2>&1")

  it("is freed, with both CVODE and RK4 (valgrind)", function()
    if not has_valgrind or instrumented() then
      pending("valgrind missing or a sanitizer build")
      return
    end
    local r = helpers.run { "valgrind", "--leak-check=full", "--errors-for-leak-kinds=definite",
      "--error-exitcode=9", "-q", helpers.HYDLUA, "-e", [[
        local hyd = require "hyd"
        local sys = hyd.system(hyd.presets.tm101644())
        for _, method in ipairs { "bdf", "rk4" } do
          assert(not pcall(sys.simulate, sys, { reference = 1, t_end = 0.3, solver = { method = method },
            controller = { update = function(t) if t > 0.1 then error("boom") end return 0.1 end } }))
          assert(not pcall(sys.simulate, sys, { reference = function(t) if t > 0.1 then error("r") end return 1 end,
            t_end = 0.3, controller = hyd.controller.pid{ kp = 1 }, solver = { method = method } }))
        end
        print("done")]] }
    assert.are.equal(0, r.code, r.stderr)
    assert.are.equal("done\n", r.stdout)
  end)
end)

describe("scripts/position_servo.lua", function()
  it("lifts the load, prints the figures and writes the CSV and the figure", function()
    local r = helpers.hydlua({ helpers.path("scripts/position_servo.lua") })
    assert.are.equal(0, r.code, r.stderr)
    for _, s in ipairs { "rise time", "overshoot", "settling time", "steady-state error", "dband/kp" } do
      assert.truthy(r.stdout:find(s, 1, true), s)
    end
    local f = assert(io.open(r.cwd .. "/out/position_servo.csv"))
    local header = f:read("l")
    f:close()
    assert.truthy(header:find(",ref [in],u [-]", 1, true))
    local png = io.open(r.cwd .. "/out/position_servo.png", "rb")
    assert.truthy(png, "no figure")
    assert.are.equal("\137PNG", png:read(4))
    png:close()
  end)
end)
