-- signal_spec.lua: the Lua API of hyd.signal (src/lua/l_signal.c): values,
-- arithmetic with numbers, breakpoints, tostring, argument errors, and the
-- three commands of TM-101644 section 4; then the signal library of issue 3
-- (pulse, sine, square, chirp, table, table.from_csv, clamp, delay,
-- rate_limit, fn).
local signal = require("hyd.signal")
local helpers = require("helpers")
local S = signal

local TOL = 1e-12

describe("hyd.signal", function()
  describe("leaves", function()
    it("const is its value at all times", function()
      local c = S.const(2.5)
      assert.equal(2.5, c(-100))
      assert.equal(2.5, c(0))
      assert.equal(2.5, c(1e6))
      assert.same({}, c:breakpoints())
    end)

    it("step is 0 before t0 and 1 from t0 (ACSL STEP)", function()
      local s = S.step(0.2)
      assert.equal(0, s(0))
      assert.equal(0, s(0.19999999))
      assert.equal(1, s(0.2))
      assert.equal(1, s(3))
      assert.same({ 0.2 }, s:breakpoints())
    end)

    it("ramp is 0 before t0 and t - t0 after (ACSL RAMP)", function()
      local r = S.ramp(0.2)
      assert.equal(0, r(0.1))
      assert.equal(0, r(0.2))
      assert.near(0.5, r(0.7), TOL)
      assert.same({ 0.2 }, r:breakpoints())
    end)

    it("accepts integers and negative times", function()
      assert.equal(1, S.step(-1)(0))
      assert.equal(3, S.const(3)(0))
      assert.near(2, S.ramp(-2)(0), TOL)
    end)
  end)

  describe("arithmetic", function()
    local s = S.step(1)

    it("combines signals", function()
      local r = S.ramp(0)
      assert.near(3, (s + r)(2), TOL)
      assert.near(-1, (s - r)(2), TOL)
      assert.near(2, (s * r)(2), TOL)
      assert.equal(-1, (-s)(1))
      assert.equal(0, (-s)(0.5))
    end)

    it("takes numbers on either side", function()
      assert.equal(3, (s + 2)(1))
      assert.equal(3, (2 + s)(1))
      assert.equal(-1, (s - 2)(1))
      assert.equal(1, (2 - s)(1))
      assert.equal(2, (2 - s)(0))
      assert.equal(0.5, (s * 0.5)(1))
      assert.equal(0.5, (0.5 * s)(1))
      assert.equal(0, (0.5 * s)(0))
    end)

    it("returns new signals and leaves its operands alone", function()
      local sum = s + 1
      assert.is_true(signal.is_signal(sum))
      assert.are_not.equal(s, sum)
      assert.equal(1, s(1))
      assert.equal(2, sum(1))
    end)

    it("keeps operands alive after their handles are gone", function()
      local sig = S.step(0.5) * 2
      collectgarbage()
      collectgarbage()
      assert.equal(2, sig(1))
    end)
  end)

  describe("is_signal", function()
    it("tells signals from other values", function()
      assert.is_true(signal.is_signal(S.step(0)))
      assert.is_true(signal.is_signal(S.const(1) + 1))
      assert.is_false(signal.is_signal(1))
      assert.is_false(signal.is_signal("step"))
      assert.is_false(signal.is_signal(nil))
      assert.is_false(signal.is_signal({}))
      assert.is_false(signal.is_signal(io.stdout))
    end)
  end)

  describe("breakpoints", function()
    it("are sorted and de-duplicated", function()
      local sig = S.ramp(0.5) + S.step(0.1) - S.step(0.5) + S.ramp(0.1) * S.step(0.3)
        + S.step(-1)
      assert.same({ -1, 0.1, 0.3, 0.5 }, sig:breakpoints())
    end)

    it("are none for constants", function()
      assert.same({}, (S.const(1) * 3 + 2):breakpoints())
    end)
  end)

  describe("tostring", function()
    it("reads like the expression", function()
      assert.equal("step(0.2)", tostring(S.step(0.2)))
      assert.equal("ramp(1)", tostring(S.ramp(1)))
      assert.equal("2.5", tostring(S.const(2.5)))
      assert.equal("0.3*(step(0.2) - step(0.7))", tostring(0.3 * (S.step(0.2) - S.step(0.7))))
      assert.equal("step(1) + 2", tostring(S.step(1) + 2))
      assert.equal("2 - step(1)", tostring(2 - S.step(1)))
      assert.equal("-step(1)", tostring(-S.step(1)))
      assert.equal("-(-step(1))", tostring(-(-S.step(1))))
      assert.equal("step(1) - (step(2) - step(3))",
        tostring(S.step(1) - (S.step(2) - S.step(3))))
      assert.equal("step(1) - -2", tostring(S.step(1) - -2))
    end)

    it("parses back as Lua to the same signal", function()
      local sig = 2 * -S.step(1) - (S.ramp(0.5) - 0.25) * -3
      local env = { step = S.step, ramp = S.ramp }
      local back = assert(load("return " .. tostring(sig), "=back", "t", env))()
      assert.equal(tostring(sig), tostring(back))
      for _, t in ipairs({ 0, 0.5, 1, 1.5, 2 }) do
        assert.near(sig(t), back(t), TOL)
      end
    end)
  end)

  describe("errors", function()
    local bad = {
      { "a string", "1", "got string" },
      { "nil", nil, "got nil" },
      { "nan", 0 / 0, "got nan" },
      { "inf", math.huge, "got inf" },
      { "-inf", -math.huge, "got -inf" },
      { "a table", {}, "got table" },
    }

    for _, case in ipairs(bad) do
      local what, v, got = case[1], case[2], case[3]

      it("step, ramp and const reject " .. what, function()
        assert.error_matches(function() S.step(v) end,
          "hyd.signal.step: t0 must be a finite number, " .. got, 1, true)
        assert.error_matches(function() S.ramp(v) end,
          "hyd.signal.ramp: t0 must be a finite number, " .. got, 1, true)
        assert.error_matches(function() S.const(v) end,
          "hyd.signal.const: v must be a finite number, " .. got, 1, true)
      end)

      it("evaluation rejects " .. what, function()
        assert.error_matches(function() return S.step(0)(v) end,
          "t must be a finite number, " .. got, 1, true)
      end)
    end

    it("constructors reject a missing argument", function()
      assert.error_matches(function() S.step() end, "t0 must be a finite number, got no value",
        1, true)
    end)

    it("arithmetic rejects non-signal operands, naming the side", function()
      local s = S.step(1)
      assert.error_matches(function() return s + "x" end,
        "bad right operand of '+': expected a signal or number, got string", 1, true)
      assert.error_matches(function() return "x" - s end,
        "bad left operand of '-': expected a signal or number, got string", 1, true)
      assert.error_matches(function() return s * {} end,
        "bad right operand of '*': expected a signal or number, got table", 1, true)
      assert.error_matches(function() return {} * s end,
        "bad left operand of '*': expected a signal or number, got table", 1, true)
      assert.error_matches(function() return s + io.stdout end,
        "expected a signal or number, got FILE*", 1, true)
    end)

    it("arithmetic rejects non-finite numbers", function()
      local s = S.step(1)
      assert.error_matches(function() return s + 0 / 0 end,
        "bad right operand of '+': expected a finite number, got nan", 1, true)
      assert.error_matches(function() return math.huge * s end,
        "bad left operand of '*': expected a finite number, got inf", 1, true)
      assert.error_matches(function() return s - -math.huge end,
        "bad right operand of '-': expected a finite number, got -inf", 1, true)
    end)

    it("does not coerce numeric strings", function()
      assert.error_matches(function() return S.step(1) + "2" end, "got string", 1, true)
      assert.error_matches(function() return "2" + S.step(1) end, "got string", 1, true)
    end)
  end)

  describe("closing", function()
    it("is idempotent and makes the signal unusable", function()
      local s = S.step(1)
      local mt = getmetatable(s)
      mt.__close(s)
      mt.__close(s)
      mt.__gc(s)
      assert.equal("hyd.Signal (closed)", tostring(s))
      assert.error_matches(function() return s(1) end, "closed signal", 1, true)
      assert.error_matches(function() return s:breakpoints() end, "closed signal", 1, true)
      assert.error_matches(function() return s + 1 end, "signal is closed", 1, true)
      assert.error_matches(function() return -s end, "closed signal", 1, true)
    end)

    it("works as a to-be-closed variable", function()
      local kept
      do
        local s <close> = S.step(1)
        kept = s * 2
        assert.equal(1, s(1))
      end
      assert.equal(2, kept(1))
    end)
  end)

  describe("the paper's commands (section 4)", function()
    it("case 1: 30 % from 0.2 s to 0.7 s", function()
      local cmd = 0.3 * (S.step(.2) - S.step(.7))
      assert.equal(0, cmd(0))
      assert.near(0.3, cmd(0.2), TOL)
      assert.near(0.3, cmd(0.5), TOL)
      assert.equal(0, cmd(0.7))
      assert.equal(0, cmd(1))
      assert.same({ 0.2, 0.7 }, cmd:breakpoints())
      assert.equal("0.3*(step(0.2) - step(0.7))", tostring(cmd))
    end)

    it("case 2: 150 %/s up to 30 %, hold, back down", function()
      local cmd = 1.5 * (S.ramp(.2) - S.ramp(.4) - S.ramp(.6) + S.ramp(.8))
      assert.equal(0, cmd(0.1))
      assert.near(0.15, cmd(0.3), TOL)
      for _, t in ipairs({ 0.4, 0.45, 0.5, 0.55, 0.6 }) do
        assert.near(0.3, cmd(t), TOL)
      end
      assert.near(0.15, cmd(0.7), TOL)
      assert.near(0, cmd(0.8), TOL)
      assert.near(0, cmd(0.9), TOL)
      assert.near(0, cmd(5), TOL)
      assert.same({ 0.2, 0.4, 0.6, 0.8 }, cmd:breakpoints())
      assert.equal("1.5*(ramp(0.2) - ramp(0.4) - ramp(0.6) + ramp(0.8))", tostring(cmd))
    end)

    it("case 3: 60 %/s up to 30 %, hold, back down", function()
      local cmd = 0.6 * (S.ramp(.1) - S.ramp(.6) - S.ramp(.7) + S.ramp(1.2))
      assert.equal(0, cmd(0.05))
      assert.near(0.15, cmd(0.35), TOL)
      assert.near(0.3, cmd(0.6), TOL)
      assert.near(0.3, cmd(0.7), TOL)
      assert.near(0.15, cmd(0.95), TOL)
      assert.near(0, cmd(1.2), TOL)
      assert.near(0, cmd(2), TOL)
      assert.same({ 0.1, 0.6, 0.7, 1.2 }, cmd:breakpoints())
    end)
  end)

  describe("library", function()
    local function env()
      local e = {}
      for k, v in pairs(S) do e[k] = v end
      return e
    end

    -- tostring reads back as Lua to a signal with the same values.
    local function round_trip(sig, times)
      local back = assert(load("return " .. tostring(sig), "=back", "t", env()))()
      assert.equal(tostring(sig), tostring(back))
      for _, t in ipairs(times) do assert.equal(sig(t), back(t)) end
    end

    it("pulse: amp on [t0, t0 + width), by name or position", function()
      local p = S.pulse{ t0 = 0.2, width = 0.5, amp = 0.3 }
      assert.equal(0, p(0.1))
      assert.equal(0.3, p(0.2))
      assert.equal(0.3, p(0.69))
      assert.equal(0, p(0.7))
      assert.same({ 0.2, 0.7 }, p:breakpoints())
      assert.equal(tostring(p), tostring(S.pulse{ 0.2, 0.5, 0.3 }))
      assert.equal(1, S.pulse{ t0 = 0, width = 1 }(0.5))   -- amp defaults to 1
      assert.equal("pulse{t0 = 0.2, width = 0.5, amp = 0.3}", tostring(p))
      round_trip(p, { 0, 0.2, 0.5, 0.7 })
    end)

    it("sine: amp sin(2 pi f (t - t0) + phase) from t0", function()
      local s = S.sine{ amp = 2, freq_hz = 5, phase = 0.5, t0 = 0.1 }
      assert.equal(0, s(0.05))
      assert.near(2 * math.sin(0.5), s(0.1), TOL)
      assert.near(2 * math.sin(2 * math.pi * 5 * 0.33 + 0.5), s(0.43), 1e-12)
      assert.same({ 0.1 }, s:breakpoints())
      assert.near(math.sin(2 * math.pi * 0.25), S.sine{ freq_hz = 1 }(0.25), TOL)
      round_trip(s, { 0, 0.1, 0.37 })
    end)

    it("square: +amp for duty of each period, -amp for the rest, edges as breakpoints", function()
      local q = S.square{ amp = 1.5, freq_hz = 10, duty = 0.25, t0 = 0.05 }
      assert.equal(0, q(0))
      assert.equal(1.5, q(0.05))
      assert.equal(1.5, q(0.074))
      assert.equal(-1.5, q(0.0751))
      assert.equal(1.5, q(0.1501))
      assert.is_true(q:periodic())
      local bps = q:breakpoints(0.35)
      assert.equal(6, #bps)
      for i, t in ipairs({ 0.05, 0.075, 0.15, 0.175, 0.25, 0.275 }) do
        assert.near(t, bps[i], 1e-15)
      end
      for _, b in ipairs(q:breakpoints(2)) do assert.are_not.equal(q(b), q(b - 1e-9)) end
      assert.equal(1, S.square{ freq_hz = 1 }(0.25))    -- defaults: amp 1, duty 0.5, t0 0
      assert.equal(-1, S.square{ freq_hz = 1 }(0.75))
      assert.error_matches(function() q:breakpoints() end, "periodic", 1, true)
      assert.is_false(S.step(1):periodic())
      round_trip(q, { 0.06, 0.08, 0.16 })
    end)

    it("chirp: sweeps f0 to f1 over [t0, t1), 0 outside; linear and log", function()
      local lin = S.chirp{ amp = 1, f0_hz = 1, f1_hz = 9, t0 = 0.5, t1 = 2.5 }
      local tau = 1
      assert.equal(0, lin(0.4))
      assert.near(math.sin(2 * math.pi * (tau + 8 * tau ^ 2 / 4)), lin(1.5), 1e-12)
      assert.equal(0, lin(2.5))
      assert.same({ 0.5, 2.5 }, lin:breakpoints())
      local lg = S.chirp{ amp = 2, f0_hz = 1, f1_hz = 100, t1 = 2, mode = "log" }
      local ph = 2 * math.pi * 2 * (100 ^ (tau / 2) - 1) / math.log(100)
      assert.near(2 * math.sin(ph), lg(tau), 1e-10)
      assert.matches('mode = "log"', tostring(lg), 1, true)
      round_trip(lg, { 0.3, 1.7 })
    end)

    it("table: piecewise linear, held at the ends, knots as breakpoints", function()
      local t = S.table{ { 0, 0 }, { 1, 2 }, { 1, 5 }, { 3, 1 } }
      assert.equal(0, t(-5))
      assert.near(1, t(0.5), TOL)
      assert.equal(5, t(1))        -- a repeated time is a jump; the later knot holds
      assert.near(3, t(2), TOL)
      assert.equal(1, t(3))
      assert.equal(1, t(10))
      assert.same({ 0, 1, 3 }, t:breakpoints())
      assert.equal(2, S.table{ { 1, 2 } }(0))
      assert.equal("table{{0, 0}, {1, 2}, {1, 5}, {3, 1}}", tostring(t))
      round_trip(t, { -1, 0.5, 1, 2, 4 })
    end)

    it("table.from_csv reads two columns by index or header name", function()
      local dir = helpers.tmpdir()
      local path = dir .. "/cmd.csv"
      local f = assert(io.open(path, "w"))
      f:write("t [s],ycmd [-],other\n0,0,9\n0.5,0.3,9\n\n1.0,0.1,9\n")
      f:close()
      local a = assert(S.table.from_csv(path, "t", "ycmd"))
      assert.near(0.15, a(0.25), TOL)
      assert.same({ 0, 0.5, 1 }, a:breakpoints())
      local b = assert(S.table.from_csv(path, 1, 3))
      assert.equal(9, b(0.7))
      local c = assert(S.table.from_csv(path))   -- columns 1 and 2
      assert.equal(tostring(a), tostring(c))
      local sig, msg = S.table.from_csv(dir .. "/missing.csv")
      assert.is_nil(sig)
      assert.matches("missing.csv", msg, 1, true)
      sig, msg = S.table.from_csv(path, "t", "nope")
      assert.is_nil(sig)
      assert.matches('vcol = "nope": no such column', msg, 1, true)
      f = assert(io.open(path, "w"))
      f:write("0,0\n1,x\n")
      f:close()
      sig, msg = S.table.from_csv(path)
      assert.is_nil(sig)
      assert.matches("line 2: expected numbers", msg, 1, true)
      f = assert(io.open(path, "w"))
      f:write("0,0\n2,1\n1,1\n")
      f:close()
      sig, msg = S.table.from_csv(path)
      assert.is_nil(sig)
      assert.matches("times must be non-decreasing", msg, 1, true)
      assert.error_matches(function() S.table.from_csv(42) end, "path must be a string", 1, true)
    end)

    it("clamp limits the value; crossings of a piecewise-linear input are breakpoints", function()
      local c = (2 * S.ramp(0)):clamp(-1, 1)
      assert.equal(0.5, c(0.25))
      assert.equal(1, c(3))
      assert.same({ 0, 0.5 }, c:breakpoints())
      local up = (2 * S.ramp(0)):clamp(0.5)   -- nil: no upper bound
      assert.equal(0.5, up(0))
      assert.equal(4, up(2))
      assert.equal("(2*ramp(0)):clamp(0.5, nil)", tostring(up))
      local s = S.sine{ freq_hz = 1 }:clamp(-0.5, 0.5)
      assert.equal(0.5, s(0.25))
      assert.near(math.sin(0.2), s(0.2 / (2 * math.pi)), TOL)
      round_trip(up, { 0, 0.1, 1 })
    end)

    it("delay shifts the signal and its breakpoints, exactly at the stop time", function()
      local d = S.step(0.1):delay(0.2)
      local b = d:breakpoints()[1]
      assert.equal(0.1 + 0.2, b)
      assert.equal(1, d(b))
      assert.equal(0, d(b - 1e-12))
      local r = (S.ramp(0) - S.ramp(1)):delay(0.5)
      assert.near(0.25, r(0.75), TOL)
      assert.same({ 0.5, 1.5 }, r:breakpoints())
      assert.equal("(ramp(0) - ramp(1)):delay(0.5)", tostring(r))
    end)

    it("rate_limit slews at +-r and follows once caught up", function()
      local y = S.step(0.1):rate_limit(2)
      assert.equal(0, y(0.1))
      assert.near(0.4, y(0.3), TOL)
      assert.equal(1, y(0.6))
      assert.same({ 0.1, 0.6 }, y:breakpoints())
      -- u rises at 1/s, drops by 0.5 at 0.5 s, holds at 1 from 1 s; r = 0.5
      local u = S.ramp(0) - S.ramp(1) - 0.5 * S.step(0.5)
      local z = u:rate_limit(0.5)
      assert.near(0.25, z(0.5), TOL)
      local bps = z:breakpoints()
      assert.near(2 / 3, bps[3], 1e-12)         -- slewing down catches u rising
      assert.near(4 / 3, bps[5], 1e-12)         -- slewing up catches the hold
      assert.near(1 / 3, z(1), 1e-12)
      assert.near(0.5, z(2), TOL)
      -- evaluation order does not matter (the trajectory is precomputed)
      local q = (0.1 * S.square{ freq_hz = 5 }):rate_limit(2)
      local fwd = {}
      for i = 0, 100 do fwd[i] = q(i / 100) end
      for i = 100, 0, -3 do assert.equal(fwd[i], q(i / 100)) end
      assert.equal("step(0.1):rate_limit(2)", tostring(y))
    end)

    it("combinators compose with arithmetic and each other", function()
      local sig = (S.pulse{ 0, 1, 2 } + S.table{ { 0, 0 }, { 1, 1 } }):clamp(0, 2.5):delay(0.5)
      assert.equal(0, sig(0.4))
      assert.near(2.25, sig(0.75), TOL)
      assert.equal(2.5, sig(1.4))
      assert.same({ 0.5, 1.0, 1.5 }, sig:breakpoints())
      round_trip(sig, { 0.4, 0.75, 1.4, 2 })
    end)

    it("fn returns the function itself, which simulate accepts", function()
      local f = function(t) return 0.1 * t end
      assert.equal(f, S.fn(f))
      assert.error_matches(function() S.fn(3) end,
        "hyd.signal.fn: expected a function(t) returning a number, got number", 1, true)
    end)

    it("drives a simulation", function()
      local hyd = require("hyd")
      local sys = hyd.system(hyd.presets.tm101644())
      local run = sys:simulate{ command = 0.3 * S.pulse{ 0.1, 0.2 }, t_end = 0.4, output_dt = 1e-2 }
      assert.equal("ok", run.status)
      assert.near(0.3, run:at(0.2, "ycmd"), TOL)
      run = sys:simulate{ command = S.fn(function(t) return t < 0.1 and 0 or 0.3 end), t_end = 0.2 }
      assert.equal("ok", run.status)
    end)

    describe("errors name the argument, the value and the rule", function()
      local cases = {
        { function() S.sine{ freq_hz = -1 } end, "hyd.signal.sine: freq_hz must be a finite number >= 0, got -1" },
        { function() S.square{ freq_hz = 0 } end, "hyd.signal.square: freq_hz must be a finite number > 0, got 0" },
        { function() S.square{ freq_hz = 1, duty = 1 } end, "hyd.signal.square: duty must be a number in (0, 1), got 1" },
        { function() S.chirp{ f0_hz = -2, f1_hz = 1, t1 = 1 } end, "hyd.signal.chirp: f0_hz must be a finite number >= 0, got -2" },
        { function() S.chirp{ f0_hz = 0, f1_hz = 1, t1 = 1, mode = "log" } end, 'hyd.signal.chirp: f0_hz must be > 0 with mode = "log", got 0' },
        { function() S.chirp{ f0_hz = 1, f1_hz = 2, t0 = 1, t1 = 0.5 } end, "hyd.signal.chirp: t1 must be > t0 (1), got 0.5" },
        { function() S.chirp{ f0_hz = 1, f1_hz = 2, t1 = 1, mode = "cubic" } end, 'hyd.signal.chirp: mode must be "linear" or "log", got "cubic"' },
        { function() S.pulse{ t0 = 0, width = -1 } end, "hyd.signal.pulse: width must be a finite number > 0, got -1" },
        { function() S.pulse{ t0 = 0 } end, "hyd.signal.pulse: width is required (a finite number > 0)" },
        { function() S.pulse{ t0 = "0", width = 1 } end, 'hyd.signal.pulse: t0 must be a finite number, got "0"' },
        { function() S.sine{ amp = 0 / 0, freq_hz = 1 } end, "hyd.signal.sine: amp must be a finite number, got nan" },
        { function() S.sine{ frq = 1 } end, 'hyd.signal.sine: unknown option \'frq\' (expected one of amp, freq_hz, phase, t0)' },
        { function() S.pulse{ 0, 1, 2, 3 } end, "hyd.signal.pulse: 4 positional values, expected at most 3 (t0, width, amp)" },
        { function() S.pulse{ 0, 1, t0 = 2 } end, "hyd.signal.pulse: t0 given both by name and as positional value 1" },
        { function() S.sine(1) end, "hyd.signal.sine: expected a table of options {amp, freq_hz, phase, t0}, got number" },
        { function() S.table{ { 1, 0 }, { 0, 1 } } end, "hyd.signal.table: knot 2 has t = 0 before knot 1's t = 1 (times must be non-decreasing)" },
        { function() S.table{ { 0, "x" } } end, 'hyd.signal.table: knot 1 must be a pair {t, v} of finite numbers, got {0, "x"}' },
        { function() S.table{ { 0, 1, 2 } } end, "knot 1 must be a pair {t, v} of finite numbers, got a table of 3 values" },
        { function() S.table{ 5 } end, "knot 1 must be a pair {t, v} of finite numbers, got 5" },
        { function() S.table{} end, "hyd.signal.table: expected at least one knot {t, v}, got none" },
        { function() S.table{ { 0, 1 }, x = 1 } end, 'hyd.signal.table: unexpected key "x"' },
        { function() S.step(0):clamp(1, 0) end, "hyd.Signal:clamp: lo = 1 must be <= hi = 0" },
        { function() S.step(0):clamp("a") end, 'hyd.Signal:clamp: lo must be a number or nil (no bound), got "a"' },
        { function() S.step(0):delay(-1) end, "hyd.Signal:delay: dt must be a finite number >= 0, got -1" },
        { function() S.step(0):rate_limit(0) end, "hyd.Signal:rate_limit: r must be a finite number > 0, got 0" },
        { function() S.sine{ freq_hz = 1 }:rate_limit(1) end, "hyd.Signal:rate_limit: the signal must be piecewise linear" },
        { function() (S.ramp(0) * S.ramp(1)):rate_limit(1) end, "got ramp(0)*ramp(1)" },
        { function() S.step(0):breakpoints("x") end, "t_end must be a finite number, got string" },
        { function() local s = S.const(0); for _ = 1, 6000 do s = s + 1 end end,
          "hyd.Signal: expression too deep (more than 5000 nested operations)" },
      }
      for i, case in ipairs(cases) do
        it(case[2], function()
          assert.error_matches(case[1], case[2], 1, true)
        end)
        assert(i)
      end
    end)
  end)
end)
