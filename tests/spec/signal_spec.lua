-- signal_spec.lua: the Lua API of hyd.signal (src/lua/l_signal.c): values,
-- arithmetic with numbers, breakpoints, tostring, argument errors, and the
-- three commands of TM-101644 section 4.
local signal = require("hyd.signal")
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
end)
