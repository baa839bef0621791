-- driver_spec.lua: what the solver driver (src/sim/drive.c, cvode.c, rk4.c) does
-- with its input: breakpoints found one at a time and bounded before the run
-- (issue 12 item 1), the step cap and declared breakpoints of a Lua function
-- command (item 6), and the same failure message for every method when the
-- accumulator runs out of gas (item 7).
local hyd = require "hyd"
local S = hyd.signal
local clock = hyd.core.clock

local sys = hyd.system(hyd.presets.tm101644())

local function final(run, name)
  local v = run:get(name)
  return v[#v]
end

describe("a pathological signal fails fast, naming itself", function()
  it("a square wave at 1e300 Hz: edges below the time resolution, at once", function()
    local s = S.square{ amp = 0.01, freq_hz = 1e300 }
    local t0 = clock()
    local run = sys:simulate{ command = s, t_end = 1 }
    assert.is_true(clock() - t0 < 2)
    assert.are.equal("failed", run.status)
    assert.matches("the command square{amp = 0.01, freq_hz = 1e+300", run.message, 1, true)
    assert.matches("below the solver's time resolution", run.message, 1, true)
    assert.are.equal(0, #run)          -- refused before the first row
  end)

  it("a square wave at 1e8 Hz: more breakpoints than max_steps, at once (was 23.9 s, 1.57 GB)", function()
    local s = S.square{ amp = 0.01, freq_hz = 1e8 }
    for _, method in ipairs({ "bdf", "adams", "rk4", "erk" }) do
      local t0 = clock()
      local run = sys:simulate{ command = s, t_end = 1, solver = { method = method } }
      assert.is_true(clock() - t0 < 2)
      assert.are.equal("failed", run.status)
      assert.matches("has up to 2e+08 breakpoints before t_end = 1 s, more than max_steps",
        run.message, 1, true)
    end
  end)

  it("as a reference too, and in a sweep (that row fails)", function()
    local pid = hyd.controller.pid{ kp = 0.45, ki = 0.6, kd = 0.001, rate_hz = 1000 }
    local run = sys:simulate{ reference = 1 + S.square{ amp = 0.01, freq_hz = 1e300 },
                              controller = pid, t_end = 1 }
    assert.are.equal("failed", run.status)
    assert.matches("the reference 1 + square{", run.message, 1, true)
    local st = hyd.sweep{ params = hyd.presets.tm101644(), vary = { ["accumulator.volume"] = { 5 } },
                          command = S.square{ amp = 0.01, freq_hz = 1e8 }, t_end = 1,
                          outputs = { x = "final:x" }, workers = 1 }
    assert.are.equal("failed", st.rows[1].status)
    assert.matches("more than max_steps", st.rows[1].message, 1, true)
  end)

  it("a square wave the budget allows runs, stopping at every edge", function()
    local run = sys:simulate{ command = S.square{ amp = 0.01, freq_hz = 500 }, t_end = 0.02,
                              output_dt = 1e-3 }
    assert.are.equal("ok", run.status)
    assert.are.equal(19, run.stats.restarts)     -- the edges at 1, 2, ..., 19 ms
  end)

  it("sig:breakpoints(t_end) is bounded: an error past the limit, a limit argument", function()
    local s = S.square{ amp = 0.01, freq_hz = 1e300 }
    local t0 = clock()
    assert.error_matches(function() s:breakpoints(1) end,
      "more than 100000 breakpoints up to t_end = 1.0; pass a larger limit", 1, true)
    assert.is_true(clock() - t0 < 2)
    local q = S.square{ amp = 1, freq_hz = 1e8 }
    assert.are.equal(200001, #q:breakpoints(1e-3, 1e6))
    assert.error_matches(function() q:breakpoints(1e-3, 1e5) end, "more than 100000", 1, true)
    assert.error_matches(function() q:breakpoints(1, 0.5) end,
      "limit must be an integer in [1, 1e9], got 0.5", 1, true)
    assert.same({ 0.2, 0.7 }, (S.step(0.2) - S.step(0.7)):breakpoints(1, 2))
  end)
end)

describe("a Lua function command", function()
  local f = function(t) return (t >= 0.2 and t < 0.25) and 0.3 or 0 end
  local pulse = sys:simulate{ command = 0.3 * S.pulse{ 0.2, 0.05 }, t_end = 0.6 }

  it("sees a 50 ms pulse as S.pulse does: its steps are capped at output_dt", function()
    assert.are.equal("ok", pulse.status)
    assert.is_true(final(pulse, "x") > 1.3)       -- the pulse moved the piston (from 0.5)
    for _, method in ipairs({ "bdf", "adams", "rk4", "erk" }) do
      local run = sys:simulate{ command = f, t_end = 0.6,
                                solver = { method = method, dt = method == "rk4" and 1e-3 or nil } }
      assert.are.equal("ok", run.status)
      assert.is.near(final(pulse, "x"), final(run, "x"), 1e-4)
    end
  end)

  it("with max_step lifted it steps over the pulse: the cap is what catches it", function()
    local run = sys:simulate{ command = S.fn(f, { max_step = 1 }), t_end = 0.6 }
    assert.are.equal("ok", run.status)
    assert.is.near(0.5, final(run, "x"), 1e-9)
  end)

  it("stops at declared breakpoints, seeing the left limit there as a signal does", function()
    local g = S.fn(f, { breakpoints = { 0.25, 0.2 }, max_step = 1 })
    assert.same({ 0.2, 0.25 }, g:breakpoints())
    assert.are.equal(1, g:max_step())
    assert.are.equal(0.3, g(0.2))                  -- callable as the function
    local run = sys:simulate{ command = g, t_end = 0.6, output_dt = 0.05 }
    assert.are.equal("ok", run.status)
    assert.is.near(final(pulse, "x"), final(run, "x"), 1e-4)
    assert.are.equal(0.3, run:at(0.2, "ycmd"))     -- the row at a breakpoint: after it
    assert.are.equal(0, run:at(0.25, "ycmd"))
    assert.is_true(run.stats.restarts >= 2)
    g:close()
    g:close()                                      -- idempotent
    assert.error_matches(function() g(0.2) end, "hyd.Fn: the function is closed", 1, true)
    assert.error_matches(function() sys:simulate{ command = g, t_end = 0.1 } end,
      "bad command: hyd.Fn is closed", 1, true)
  end)

  it("S.fn checks its options", function()
    assert.are.equal(f, S.fn(f))
    assert.error_matches(function() S.fn(f, { breakpoints = { 0.1, "x" } }) end,
      "hyd.signal.fn: breakpoints[2] must be a finite number, got string", 1, true)
    assert.error_matches(function() S.fn(f, { max_step = 0 }) end,
      "hyd.signal.fn: max_step must be a finite number > 0", 1, true)
    assert.error_matches(function() S.fn(f, { breakpoint = { 1 } }) end, "breakpoint", 1, true)
    assert.error_matches(function() S.fn(f, 3) end, "options must be a table", 1, true)
  end)

  it("runs in a sweep as in simulate", function()
    local g = S.fn(f, { breakpoints = { 0.2, 0.25 } })
    local st = hyd.sweep{ params = hyd.presets.tm101644(), vary = { ["accumulator.volume"] = { 5 } },
                          command = g, t_end = 0.6, output_dt = 1e-3, outputs = { x = "final:x" } }
    local run = sys:simulate{ command = g, t_end = 0.6, output_dt = 1e-3 }
    assert.are.equal("ok", st.rows[1].status)
    assert.are.equal(final(run, "x"), st.rows[1].x)
  end)
end)

describe("out of memory", function()
  local helpers = require "helpers"
  local asan = helpers.run({ "sh", "-c", 'ldd "$0" | grep -q libasan', helpers.HYDLUA }).code == 0
    or (os.getenv("LD_PRELOAD") or ""):match("asan")

  -- A 32-worker sweep under ulimit -v: runs fail their rows with "out of memory",
  -- none crashes the process (it did, in N_VClone inside CVodeInit, and in
  -- SUNDIALS' own unchecked clones at the first step). ASan reserves more address
  -- space than any such limit, so that stage skips it.
  local script = [[
    local hyd = require("hyd")
    local S = hyd.signal
    local vols = {}
    for i = 1, 64 do vols[i] = 2 + i / 16 end
    local st = hyd.sweep{ params = hyd.presets.tm101644(), vary = { ["accumulator.volume"] = vols },
      command = 0.3 * (S.step(0.2) - S.step(0.7)), t_end = 1, output_dt = 1e-4,
      outputs = { x = "final:x" }, workers = 32 }
    local ok, failed, other = 0, 0, {}
    for _, r in ipairs(st.rows) do
      if r.status == "ok" then ok = ok + 1
      else
        failed = failed + 1
        if not r.message:match("out of memory") then other[#other + 1] = r.message end
      end
    end
    print(("rows %d ok %d failed %d other %d %s"):format(#st.rows, ok, failed, #other, other[1] or ""))
  ]]
  for _, kb in ipairs({ 300000, 200000, 150000 }) do
    it(("fails rows, not the process, under ulimit -v %d"):format(kb), function()
      if asan then return end
      local dir = helpers.tmpdir()
      local path = dir .. "/oom.lua"
      local f = assert(io.open(path, "w"))
      f:write(script)
      f:close()
      local r = helpers.run({ "sh", "-c", ("ulimit -v %d && exec \"$0\" \"$1\""):format(kb),
                              helpers.HYDLUA, path })
      assert.are.equal(0, r.code, r.stderr)
      assert.matches("^rows 64 ok %d+ failed %d+ other 0", r.stdout)
    end)
  end
end)
