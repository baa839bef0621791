-- robust_reported_spec.lua: inputs that crashed hydlua or were silently
-- misread, found for issue 7 in files owned elsewhere (src/lua/l_system.c,
-- src/sim/signal.c, lua/hyd/linear.lua) and reported to the lead with a fix.
-- Each check runs in its own hydlua process, so a crash (or an ASan abort in the
-- sanitizer build) fails that test alone instead of taking busted down with it.
local helpers = require "helpers"

-- Runs a Lua chunk under this build's hydlua; returns the result of helpers.run.
local function hydlua(code)
  return helpers.hydlua { "-e", "local hyd = require 'hyd'; local S = hyd.signal; "
    .. "local sys = hyd.system(hyd.presets.tm101644()); " .. code }
end

local function crashed(r)
  return r.code >= 128 or r.stderr:find("AddressSanitizer", 1, true)
    or r.stderr:find("runtime error:", 1, true)
end

-- The child must exit 0 without a crash; it prints what it found on stdout.
local function clean(r)
  assert(not crashed(r), ("crashed (status %d): %s"):format(r.code, r.stderr:sub(1, 2000)))
  assert(r.code == 0, ("status %d: %s"):format(r.code, r.stderr))
  return r.stdout
end

describe("reported: solver.atol as a table (l_system.c: state_names has no NULL sentinel)", function()
  -- check_keys() walks keys[] until NULL; state_names[HYD_NSTATE] has none, so any
  -- atol table reads past the array (ASan: global-buffer-overflow in check_keys).
  it("accepts per-state tolerances and refuses an unknown state, without reading past the key list", function()
    local out = clean(hydlua [[
      local r = sys:simulate { command = 0.3 * S.step(0.2), t_end = 0.3,
        solver = { atol = { yv = 1e-6, x = 1e-6, xdot = 1e-5, pcap = 1e-3, prod = 1e-3, delvol = 1e-5 } } }
      io.write(r.status, "\n")
      local ok, err = pcall(sys.simulate, sys, { command = 0, t_end = 0.1, solver = { atol = { zz = 1 } } })
      io.write(tostring(ok), " ", err, "\n")
    ]])
    assert.matches("^ok\n", out)
    assert.matches("false [^\n]*unknown option 'zz'", out)
  end)
end)

describe("reported: hyd.sweep's solver.atol as a table (l_sweep.c: the same missing sentinel)", function()
  -- l_sweep.c copies read_solver, and its state_names[HYD_NSTATE] has no NULL either.
  it("accepts per-state tolerances and refuses an unknown state", function()
    local out = clean(hydlua [[
      local sw = require "hyd.sweep"
      local sweep = type(sw) == "table" and sw.sweep or sw
      local function run(atol)
        return pcall(sweep, { params = hyd.presets.tm101644(), vary = { ["valve.bandwidth_hz"] = { 25 } },
          command = 0.3 * S.step(0.2), t_end = 0.3, outputs = { peak = "max:x" },
          solver = { atol = atol }, workers = 1 })
      end
      io.write(tostring((run { x = 1e-6 })), "\n")
      local ok, err = run { zz = 1 }
      io.write(tostring(ok), " ", tostring(err), "\n")
    ]])
    assert.matches("^true\n", out)
    assert.matches("false [^\n]*zz", out)
  end)
end)

describe("reported: solver.max_steps and max_events (l_system.c: unchecked cast to long)", function()
  -- (long)v of a non-integer or huge double: 0.5 becomes 0 (fails at once), 1e30
  -- is undefined behaviour (LONG_MIN here: "more than max_steps = -9223372036854775808").
  it("refuses a non-integer or out-of-range max_steps / max_events, naming the option", function()
    local out = clean(hydlua [[
      for _, key in ipairs { "max_steps", "max_events" } do
        for _, v in ipairs { 0.5, 2.5, 1e30, 2^63 } do
          local ok, err = pcall(sys.simulate, sys, { command = 0.3 * S.step(0.2), t_end = 1, solver = { [key] = v } })
          io.write(key, " ", tostring(v), " ", tostring(ok), " ", ok and "accepted" or err, "\n")
        end
      end
    ]])
    for line in out:gmatch("[^\n]+") do
      assert.matches("^(%S+) %S+ false .*%1", line)
    end
    assert.are.equal(8, select(2, out:gsub("\n", "")))
  end)
end)

describe("reported: deeply nested signals (signal.c: recursive eval, release, format)", function()
  -- s = s + 1 a million times: eval recurses 1e6 deep (segfault from ~2e5), and
  -- releasing the tree does too (segfault from ~5e5). Either a depth limit with an
  -- error, or iteration; never a crash.
  it("does not crash hydlua on a signal a million operations deep", function()
    local r = hydlua [[
      local s = S.const(0)
      local ok, err = pcall(function() for i = 1, 1000000 do s = s + 1 end end)
      if ok then
        io.write("built ", tostring(s(0.5)), "\n")
      else
        io.write("refused ", tostring(err), "\n")
      end
      s = nil
      collectgarbage(); collectgarbage()
      io.write("freed\n")
    ]]
    local out = clean(r)
    assert.matches("freed\n$", out)
    assert.is_truthy(out:match("^built 1000000") or out:match("^refused [^\n]*deep"), out)
  end)
end)

describe("reported: linearize{ paper_assumptions = ... } (linear.lua: any truthy value)", function()
  it("refuses a non-boolean paper_assumptions", function()
    local out = clean(hydlua [[
      for _, v in ipairs { "no", 0, {} } do
        local ok, err = pcall(sys.linearize, sys, { x = 8.5, paper_assumptions = v })
        io.write(tostring(ok), " ", tostring(err), "\n")
      end
    ]])
    for line in out:gmatch("[^\n]+") do
      assert.matches("^false .*paper_assumptions", line)
    end
  end)
end)

describe("reported: actuator.end_stop read in C (l_system.c: any non-string is \"listing\")", function()
  it("hyd.core.system refuses an end_stop that is not a string", function()
    local out = clean(hydlua [[
      for _, v in ipairs { {}, true } do
        local p = hyd.presets.tm101644()
        p.actuator.end_stop = v
        local ok, err = pcall(hyd.core.system, p)
        io.write(tostring(ok), " ", tostring(err), "\n")
      end
    ]])
    for line in out:gmatch("[^\n]+") do
      assert.matches("^false .*end_stop", line)
    end
  end)
end)

describe("reported: userdata types added since (l_system.c hyd.PID: no __gc, no __close)", function()
  -- Issue 7: every userdata has __gc and __close, and a closed object raises on use.
  -- Internal guards that never reach a script are exempt.
  it("gives every hyd.* userdata type a script can hold __gc and __close", function()
    local out = clean(hydlua [[
      local INTERNAL = { ["hyd.SweepGuard"] = true }
      local missing = {}
      for name, mt in pairs(debug.getregistry()) do
        if type(name) == "string" and name:match("^hyd%.%u") and type(mt) == "table"
            and not INTERNAL[name]
            and (type(mt.__gc) ~= "function" or type(mt.__close) ~= "function") then
          missing[#missing + 1] = name
        end
      end
      table.sort(missing)
      io.write("missing: ", table.concat(missing, " "), "\n")
    ]])
    assert.are.equal("missing: \n", out)
  end)
end)

describe("reported: system_new leaves part of the box uninitialised (l_system.c: b->si)", function()
  -- lua_newuserdatauv does not zero: a field read before it is set (b->si, "the
  -- parameter set was given in SI") is whatever the allocator left there, so runs
  -- of the in-lbf preset sometimes came back in metres (x max 0.236 instead of 9.28).
  it("gives runs of the in-lbf preset in inches, every time", function()
    local out = clean(hydlua [[
      local bad = 0
      for i = 1, 200 do
        local junk = {}
        for j = 1, i % 7 do junk[j] = string.rep("\255", 64 * j) end
        local r
        do r = hyd.system(hyd.presets.tm101644()):simulate { command = 0.1, t_end = 0.01 } end
        if r:unit("x") ~= "in" then bad = bad + 1 end
        if i % 10 == 0 then collectgarbage() end
      end
      io.write("bad ", bad, "\n")
    ]])
    assert.are.equal("bad 0\n", out)
  end)
end)
