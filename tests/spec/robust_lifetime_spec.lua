-- robust_lifetime_spec.lua: the userdata hyd.System, hyd.Run and hyd.Signal.
-- Each has __gc and __close (one idempotent close), a closed object raises on use
-- instead of crashing, `local x <close> = ...` works, and a run owns what it
-- needs: it stays valid after its system and its command are collected.
local hyd = require "hyd"
local S = hyd.signal

local case1 = 0.3 * (S.step(0.2) - S.step(0.7))
local function new_system() return hyd.system(hyd.presets.tm101644()) end
local function new_run(sys) return (sys or new_system()):simulate { command = case1, t_end = 0.5 } end

local function raises_closed(what, f, ...)
  local ok, err = pcall(f, ...)
  assert(not ok, what .. ": no error on a closed object")
  assert(tostring(err):find("closed", 1, true), what .. ": " .. tostring(err))
end

describe("userdata metatables", function()
  it("give each type __gc, __close and __name", function()
    local reg = debug.getregistry()
    for _, name in ipairs { "hyd.System", "hyd.Run", "hyd.Signal" } do
      local mt = reg[name]
      assert.is_table(mt, name)
      assert.is_function(mt.__gc, name .. ".__gc")
      assert.is_function(mt.__close, name .. ".__close")
      assert.are.equal(name, mt.__name)
    end
    assert.are.equal(debug.getregistry()["hyd.System"], getmetatable(new_system()))
    assert.are.equal(debug.getregistry()["hyd.Run"], getmetatable(new_run()))
    assert.are.equal(debug.getregistry()["hyd.Signal"], getmetatable(case1))
  end)
end)

describe("a closed hyd.System", function()
  it("raises on every method, and closing again is harmless", function()
    local sys = new_system()
    sys:close()
    raises_closed("simulate", sys.simulate, sys, { command = case1, t_end = 0.1 })
    raises_closed("params", sys.params, sys)
    raises_closed("derived", sys.derived, sys)
    raises_closed("trim", sys.trim, sys, { x = 8.5 })
    raises_closed("linearize", sys.linearize, sys, { x = 8.5 })
    raises_closed("linearize (paper)", sys.linearize, sys, { x = 8.5, paper_assumptions = true })
    assert.has_no_error(function() sys:close() end)
    assert.matches("closed", tostring(sys))
  end)

  it("is closed by <close> at the end of its block and by an explicit __gc", function()
    local outer
    do
      local sys <close> = new_system()
      outer = sys
      assert.are.equal("ok", sys:simulate { command = case1, t_end = 0.1 }.status)
    end
    raises_closed("after <close>", outer.simulate, outer, { command = case1, t_end = 0.1 })
    local sys = new_system()
    getmetatable(sys).__gc(sys)
    raises_closed("after __gc", sys.derived, sys)
  end)

  it("refuses methods called on the wrong type", function()
    local run, sys = new_run(), new_system()
    assert.has_error(function() sys.simulate(run, { command = case1 }) end, nil)
    local ok, err = pcall(sys.derived, case1)
    assert.is_false(ok)
    assert.matches("hyd.System expected, got hyd.Signal", err)
  end)
end)

describe("a closed hyd.Run", function()
  it("raises on every method and field, closing again is harmless", function()
    local run = new_run()
    run:close()
    raises_closed("columns", run.columns, run)
    raises_closed("get", run.get, run, "x")
    raises_closed("at", run.at, run, 0.1, "x")
    raises_closed("max", run.max, run, "x")
    raises_closed("min", run.min, run, "x")
    raises_closed("unit", run.unit, run, "x")
    raises_closed("write_csv", run.write_csv, run, os.tmpname())
    raises_closed("#", function() return #run end)
    raises_closed("stats", function() return run.stats end)
    raises_closed("status", function() return run.status end)
    assert.has_no_error(function() run:close() end)
    assert.has_no_error(function() getmetatable(run).__gc(run) end)
    assert.matches("closed", tostring(run))
  end)

  it("works inside `local run <close> = ...` and is closed after the block", function()
    local sys = new_system()
    local outer
    do
      local run <close> = sys:simulate { command = case1, t_end = 0.5 }
      outer = run
      assert.are.equal(1001, #run)   -- output_dt defaults to t_end / 1000
      assert.are.equal("ok", run.status)
    end
    raises_closed("after <close>", outer.get, outer, "x")
    -- closed by an error unwinding the block, too
    local escaped
    local ok = pcall(function()
      local run <close> = sys:simulate { command = case1, t_end = 0.1 }
      escaped = run
      error("unwind")
    end)
    assert.is_false(ok)
    raises_closed("after error", escaped.get, escaped, "x")
  end)

  it("stays valid after its system is collected", function()
    local weak = setmetatable({}, { __mode = "v" })
    local run
    do
      local sys = new_system()
      weak.sys = sys
      run = sys:simulate { command = case1, t_end = 1 }
    end
    collectgarbage(); collectgarbage()
    assert.is_nil(weak.sys, "the system was not collected")
    assert.are.equal(1001, #run)
    assert.is_true(run:max("x") > 5, "max x = " .. tostring(run:max("x")))
    assert.is_number(run:at(0.75, "x"))
    assert.are.equal("ok", run.status)
    assert.is_true(run.stats.steps > 0)
  end)

  it("stays valid after its system is closed", function()
    local sys = new_system()
    local run = sys:simulate { command = case1, t_end = 1 }
    sys:close()
    collectgarbage()
    assert.are.equal(1001, #run:get("x"))
  end)

  it("keeps its command alive: closing and collecting the signal changes nothing", function()
    local run
    do
      local sig = 0.3 * S.step(0.1)
      run = new_system():simulate { command = sig, t_end = 0.2 }
      getmetatable(sig).__close(sig)
    end
    collectgarbage(); collectgarbage()
    assert.are.equal(0.3, run:max("ycmd"))
    assert.are.equal(0, run:at(0.05, "ycmd"))
  end)
end)

describe("a closed hyd.Signal", function()
  it("raises on call, arithmetic, breakpoints and as a command", function()
    local s = S.step(0.2) + S.ramp(0.3)
    getmetatable(s).__close(s)
    raises_closed("call", s, 0.1)
    raises_closed("+", function() return s + 1 end)
    raises_closed("* (right)", function() return 2 * s end)
    raises_closed("unary -", function() return -s end)
    raises_closed("breakpoints", s.breakpoints, s)
    raises_closed("command", function() return new_system():simulate { command = s, t_end = 0.1 } end)
    assert.matches("closed", tostring(s))
    assert.has_no_error(function() getmetatable(s).__gc(s) end)
  end)

  it("works with <close>, and its expressions outlive their parts", function()
    local sum
    do
      local a <close> = S.step(0.2)
      local b <close> = S.ramp(0.4)
      sum = a - b
    end
    collectgarbage()
    assert.are.equal(1, sum(0.3))
    assert.is.near(0.9, sum(0.5), 1e-12)
  end)
end)

describe("many objects", function()
  it("are created, closed and collected in any order without trouble", function()
    local sys = new_system()
    local keep = {}
    for i = 1, 300 do
      local run = sys:simulate { command = case1 * (i % 3), t_end = 0.05 }
      if i % 3 == 0 then run:close() elseif i % 3 == 1 then keep[#keep + 1] = run end
      if i % 50 == 0 then collectgarbage() end
    end
    sys:close()
    collectgarbage(); collectgarbage()
    for _, run in ipairs(keep) do assert.are.equal(1001, #run) end
  end)
end)
