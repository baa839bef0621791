-- robust_failure_spec.lua: what happens when a run cannot finish.
--
-- The documented regime (README, API summary): a solver failure does not raise;
-- sys:simulate returns the run with status "failed", a message naming the time
-- and CVODE's flag, run.t_fail, and every row computed before the failure. An
-- error in a Lua command function is different: it is the script's error, so
-- simulate raises it, with the function's traceback and the time it happened.
-- The C side frees everything on both paths (ASan/LSan and valgrind in .ci/run
-- check that; the loops below give them something to find).
local hyd = require "hyd"
local helpers = require "helpers"
local S = hyd.signal

local sys = hyd.system(hyd.presets.tm101644())
local case1 = 0.3 * (S.step(0.2) - S.step(0.7))

local HUGE = math.huge   -- an upvalue: global lookups are slow in busted's environment
local function finite(v) return v == v and v ~= HUGE and v ~= -HUGE end

-- Every cell of a run is a finite number; returns the first offender or nil.
local function first_nonfinite(run)
  for _, c in ipairs(run:columns()) do
    for i, v in ipairs(run:get(c)) do
      if not finite(v) then return ("%s[%d] = %s"):format(c, i, tostring(v)) end
    end
  end
end

-- A failed run: status, message with the time and the flag, the rows before it.
local function assert_failed(run)
  assert.are.equal("failed", run.status)
  assert.is_string(run.message)
  local t = run.message:match("at t = ([%d%.e%-%+]+) s")
  assert(t, "message without the time: " .. run.message)
  assert.is_number(run.t_fail)
  assert.is.near(run.t_fail, tonumber(t), 1e-9 * math.max(1, run.t_fail))
  -- CVODE's flag is cited only with CVODE's own words (RK4's and the driver's
  -- failures are not CVODE's), and then it is run.flag
  local cited = run.message:match("%(CVODE flag (%-%d+)%)")
  if cited then assert.are.equal(run.flag, tonumber(cited)) end
  assert.is_number(run.flag)
  assert.is_true(run.flag < 0)
  assert.is_true(#run >= 1)
  assert.are.equal(#run, run.stats.rows)
  local ts = run:get("t")
  assert.are.equal(0, ts[1])
  for i = 2, #ts do assert.is_true(ts[i] > ts[i - 1]) end
  assert.is_true(ts[#ts] <= run.t_fail + 1e-12)
  assert.is_nil(first_nonfinite(run))
end

describe("solver failure", function()
  it("returns the rows so far with status 'failed' when max_steps is tiny", function()
    local run = sys:simulate { command = case1, t_end = 1, solver = { max_steps = 10 } }
    assert_failed(run)
    assert.matches("max_steps", run.message)
    assert.is_true(run.t_fail > 0 and run.t_fail < 1)
    -- the rows up to t_fail are the ones a complete run has there
    local full = sys:simulate { command = case1, t_end = 1 }
    assert.are.equal("ok", full.status)
    local n = #run
    assert.is.near(full:get("x")[n], run:get("x")[n], 1e-6)
    -- and the failed run is an ordinary run otherwise
    local x, tx = run:max("x")
    assert.is_number(x); assert.is_number(tx)
    assert.is_number(run:at(run:get("t")[n], "pcap"))
    assert.is.string(tostring(run))
    assert.matches("failed", tostring(run))
  end)

  it("fails with CVODE's own flag and words when the tolerance cannot be met", function()
    local run = sys:simulate { command = case1, t_end = 1, solver = { rtol = 1e-300 } }
    assert_failed(run)
    assert.are.equal(0, run.t_fail)
    assert.are.equal(1, #run)                    -- the initial row
    assert.matches("CVode", run.message)
    assert.matches("%(CVODE flag %-2%): CVode: ", run.message)   -- CV_TOO_MUCH_ACC, in CVODE's words
  end)

  it("fails at the step limit when the system is too stiff for the method", function()
    local p = hyd.presets.tm101644()
    p.fluid.bulk_modulus = 1e11                  -- hydraulic modes far beyond the valve's
    local stiff = hyd.system(p)
    local run = stiff:simulate { command = case1, t_end = 1, solver = { method = "adams", max_steps = 5000 } }
    assert_failed(run)
    assert.matches("max_steps = 5000", run.message)
    -- BDF, the default, is made for it
    assert.are.equal("ok", stiff:simulate { command = case1, t_end = 1 }.status)
  end)

  it("fails, not chatters forever, when max_events is reached", function()
    local run = sys:simulate { command = case1, t_end = 1, solver = { max_events = 3 } }
    assert_failed(run)
    assert.matches("max_events = 3", run.message)
  end)

  it("writes a failed run's rows to CSV like any run", function()
    local run = sys:simulate { command = case1, t_end = 1, solver = { max_steps = 10 } }
    local path = helpers.tmpdir() .. "/failed.csv"
    assert.is_true(run:write_csv(path))
    local n = 0
    for _ in io.lines(path) do n = n + 1 end
    assert.are.equal(#run + 1, n)
  end)

  it("can fail many times in a row (the C side frees what each failure held)", function()
    for i = 1, 200 do
      local run = sys:simulate { command = case1, t_end = 1, output_dt = 1e-3,
                                 solver = { max_steps = 5 + i % 50 } }
      assert.are.equal("failed", run.status)
      if i % 50 == 0 then collectgarbage() end
    end
  end)
end)

describe("an error in a Lua command function", function()
  local function controller(t)
    if t > 0.25 then error("controller exploded") end
    return 0.3
  end

  it("raises from simulate with the message, its traceback and the time", function()
    local ok, err = pcall(sys.simulate, sys, { command = controller, t_end = 1 })
    assert.is_false(ok)
    assert.matches("command function failed at t = 0%.25%d* s", err)
    assert.matches("controller exploded", err)
    assert.matches("stack traceback:", err)
    assert.matches("robust_failure_spec%.lua:%d+: in function", err)
  end)

  it("reports an error at t = 0 and an error object that is not a string", function()
    local ok, err = pcall(sys.simulate, sys, { command = function() error("at once") end, t_end = 1 })
    assert.is_false(ok)
    assert.matches("t = 0 s", err)
    assert.matches("at once", err)
    ok, err = pcall(sys.simulate, sys, { command = function() error({ code = 7 }) end, t_end = 1 })
    assert.is_false(ok)
    assert.matches("error object is a table value", err)
  end)

  it("refuses a command function that returns no finite number, naming the time", function()
    for _, ret in ipairs { function() end, function() return 0 / 0 end,
                           function() return math.huge end, function() return "0.3" end,
                           function(t) if t > 0.5 then return nil end return 0 end } do
      local ok, err = pcall(sys.simulate, sys, { command = ret, t_end = 1 })
      assert.is_false(ok)
      assert.matches("command function returned %a+ at t = [%d%.e%-]+ s, expected a finite number", err)
    end
  end)

  it("catches a yield across the solver and other misuse inside the callback", function()
    local ok, err = pcall(sys.simulate, sys, { command = function() coroutine.yield(1) end, t_end = 1 })
    assert.is_false(ok)
    assert.matches("command function failed", err)
    -- inside a coroutine the yield still cannot cross CVODE's C frames
    local co = coroutine.wrap(function()
      return pcall(sys.simulate, sys, { command = function() coroutine.yield(1) end, t_end = 1 })
    end)
    ok, err = co()
    assert.is_false(ok)
    assert.matches("yield across", err)
  end)

  it("survives a callback that collects garbage, closes the system or simulates again", function()
    local calls = 0
    local run = sys:simulate { command = function(t)
      calls = calls + 1
      if calls % 100 == 0 then collectgarbage() end
      return t >= 0.2 and 0.3 or 0
    end, t_end = 0.5 }
    assert.are.equal("ok", run.status)
    -- a nested simulation inside the callback is independent
    local inner
    run = sys:simulate { command = function()
      if not inner then inner = sys:simulate { command = case1, t_end = 0.3 } end
      return 0
    end, t_end = 0.1 }
    assert.are.equal("ok", run.status)
    assert.are.equal("ok", inner.status)
    -- closing the system mid-run does not pull the model from under the solver
    local victim = hyd.system(hyd.presets.tm101644())
    run = victim:simulate { command = function() victim:close(); return 0.1 end, t_end = 0.1 }
    assert.are.equal("ok", run.status)
    assert.has_error(function() victim:simulate { command = 0, t_end = 0.1 } end)
  end)

  it("can raise many times in a row without leaking the function or the run", function()
    for i = 1, 200 do
      local ok = pcall(sys.simulate, sys, { command = function(t)
        if t > 0.001 * i then error("stop " .. i) end
        return 0.3
      end, t_end = 1 })
      assert.is_false(ok)
    end
    collectgarbage(); collectgarbage()
    local before = collectgarbage("count")
    for i = 1, 100 do pcall(sys.simulate, sys, { command = function() error("x" .. i) end, t_end = 1 }) end
    collectgarbage(); collectgarbage()
    assert.is_true(collectgarbage("count") < before + 64, "the Lua heap grew")
  end)

  it("ends a hydlua script with status 1 and the traceback on stderr", function()
    local dir = helpers.tmpdir()
    local f = assert(io.open(dir .. "/boom.lua", "w"))
    f:write([[
local hyd = require "hyd"
local sys = hyd.system(hyd.presets.tm101644())
local run = sys:simulate { command = function(t)
  if t > 0.3 then error("valve stuck") end
  return 0.3
end, t_end = 1 }
]])
    f:close()
    local r = helpers.hydlua({ dir .. "/boom.lua" }, { cwd = dir })
    assert.are.equal(1, r.code)
    assert.matches("^hydlua: ", r.stderr)
    assert.matches("command function failed at t = 0%.3%d* s", r.stderr)
    assert.matches("valve stuck", r.stderr)
    assert.matches("stack traceback", r.stderr)
  end)
end)
