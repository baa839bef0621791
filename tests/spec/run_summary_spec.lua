-- run_summary_spec.lua: run:summary() and run:slice() (lua/hyd/run.lua),
-- on the paper's case 1.
local hyd = require("hyd")
require("hyd.run")
local helpers = require("helpers")

describe("run:summary and run:slice", function()
  local run
  setup(function()
    local S = hyd.signal
    local sys = hyd.system(hyd.presets.tm101644())
    run = sys:simulate{ command = 0.3 * (S.step(0.2) - S.step(0.7)), t_end = 1, output_dt = 1e-3 }
  end)

  it("summary gives the extremes of every column with their times", function()
    local s = run:summary()
    for _, name in ipairs(run:columns()) do
      local e = assert(s[name], name)
      local mx, tmx = run:max(name)
      local mn, tmn = run:min(name)
      assert.equal(mx, e.max)
      assert.equal(tmx, e.t_max)
      assert.equal(mn, e.min)
      assert.equal(tmn, e.t_min)
      assert.equal(run:unit(name), e.unit)
      assert.equal(run:get(name)[1], e.first)
      assert.equal(run:get(name)[#run], e.last)
    end
    assert.near(14.56, s.qcapg.max, 0.01)   -- README's case 1 figure
    assert.equal(0.5, s.x.first)
  end)

  it("summary takes a list of names", function()
    local s = run:summary{ "x", "xdot" }
    assert.truthy(s.x)
    assert.is_nil(s.pcap)
    assert.error_matches(function() run:summary{ "nope" } end, "unknown column 'nope'", 1, true)
    assert.error_matches(function() run:summary("x") end,
      "run:summary: names must be a list of column names, got string", 1, true)
  end)

  it("slice keeps the samples in [t0, t1] and reads like a run", function()
    local sl = run:slice(0.2, 0.5)
    local t = sl:get("t")
    assert.equal(301, #sl)
    assert.equal(301, sl:nrows())
    assert.near(0.2, t[1], 1e-12)
    assert.near(0.5, t[#t], 1e-12)
    assert.same(run:columns(), sl:columns())
    assert.equal("in", sl:unit("x"))
    assert.equal(run:at(0.3345, "x"), sl:at(0.3345, "x"))
    local mx, tmx = sl:max("xdot")
    assert.equal(select(1, run:max("xdot")), mx)   -- the peak velocity lies inside
    assert.is_true(tmx >= 0.2 and tmx <= 0.5)
    assert.equal(sl:summary().x.max, (sl:max("x")))
    assert.equal("ok", sl.status)
    assert.equal(0.2, sl.t0)
    local sub = sl:slice(0.25, 0.3)
    assert.equal(51, #sub)
    assert.equal(0, #run:slice(2, 3))
    assert.same({}, run:slice(2, 3):summary())
    assert.matches("hyd.Slice %(301 rows", tostring(sl))
  end)

  it("slice outlives the run's close and writes CSV like the run", function()
    local S = hyd.signal
    local r = hyd.system(hyd.presets.tm101644()):simulate{ command = 0.3 * S.step(0.1), t_end = 0.2,
      output_dt = 0.01 }
    local sl = r:slice(0.05, 0.15)
    r:close()
    assert.equal(11, #sl)
    local dir = helpers.tmpdir()
    assert.is_true(sl:write_csv(dir .. "/s.csv", { "t", "x" }))
    local f = assert(io.open(dir .. "/s.csv"))
    assert.equal("t [s],x [in]", f:read("l"))
    local first = f:read("l")
    f:close()
    assert.equal(hyd.core.fmt(sl:get("t")[1]) .. "," .. hyd.core.fmt(sl:get("x")[1]), first)
    assert.equal("0.05", first:match("^[^,]*"))   -- the shortest that reads back, as the run's
  end)

  it("rejects bad windows and names", function()
    assert.error_matches(function() run:slice(1, 0) end, "run:slice: t0 = 1 must be <= t1 = 0", 1, true)
    assert.error_matches(function() run:slice("a", 1) end, "run:slice: t0 must be a number, got string", 1, true)
    assert.error_matches(function() run:slice(0, 0 / 0) end, "run:slice: t1 must be a number, got nan", 1, true)
    local sl = run:slice(0, 0.1)
    assert.error_matches(function() sl:get("nope") end, "slice:get: unknown column 'nope'", 1, true)
    assert.error_matches(function() sl:at(0.5, "x") end, "outside the slice's", 1, true)
  end)
end)
