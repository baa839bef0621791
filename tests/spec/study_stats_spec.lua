-- study_stats_spec.lua: st:stats(col), st:plot(path, ...) and progress = true to a
-- file (issue 18).
local helpers = require("helpers")
local hyd = require("hyd")
local S = hyd.signal

local function study(values, extra)
  local o = { params = hyd.presets.tm101644(), vary = { ["valve.bandwidth_hz"] = values },
    command = 0.3 * S.step(0.01), t_end = 0.03, outputs = { peak = "max:xg", x_end = "final:x" },
    workers = 1, progress = false }
  for k, v in pairs(extra or {}) do o[k] = v end
  return hyd.sweep(o)
end

describe("study:stats", function()
  it("gives mean, sd, min, max and type-7 percentiles over the rows with a value", function()
    local st = study { 10, 20, 30, 40, 50, -1 }          -- the last row is refused
    assert.are.equal(1, st.failed)
    local s = st:stats("valve.bandwidth_hz", { percentiles = { 0, 10, 25, 50, 100 } })
    assert.are.equal(5, s.n)                              -- the failed run's row is left out
    assert.are.equal(1, s.missing)
    local o = st:stats("peak", { percentiles = { 10, 25, 75 } })
    assert.are.equal(5, o.n)
    assert.are.equal(1, o.missing)
    -- the same figures by hand from the column
    local x = {}
    for _, r in ipairs(st.rows) do if r.status == "ok" then x[#x + 1] = r.peak end end
    table.sort(x)
    local m = (x[1] + x[2] + x[3] + x[4] + x[5]) / 5
    local var = 0
    for i = 1, 5 do var = var + (x[i] - m) ^ 2 end
    assert.is.near(m, o.mean, 1e-12 * math.abs(m))
    assert.is.near(math.sqrt(var / 4), o.sd, 1e-12 * math.abs(m))
    assert.are.equal(x[1], o.min)
    assert.are.equal(x[5], o.max)
    assert.are.equal(x[3], o.median)
    assert.is.near(x[1] + 0.4 * (x[2] - x[1]), o.p[10], 1e-12 * math.abs(m))   -- h = 1.4
    assert.are.equal(x[2], o.p[25])                                            -- h = 2
    assert.are.equal(x[4], o.p[75])
    local b = st:where(function(r) return r.status == "ok" end):stats("valve.bandwidth_hz",
      { percentiles = { 0, 10, 25, 50, 100 } })
    assert.are.same({ [0] = 10, [10] = 14, [25] = 20, [50] = 30, [100] = 50 }, b.p)
    assert.are.equal(30, b.mean)
    assert.is.near(math.sqrt(250), b.sd, 1e-12)
  end)

  it("refuses an unknown column, a bad percentile and a column without values", function()
    local st = study { 25 }
    assert.error_matches(function() st:stats("peek") end, "unknown column", 1, true)
    assert.error_matches(function() st:stats("peak", { percentiles = { 101 } }) end, "[0, 100]", 1, true)
    assert.error_matches(function() st:stats("peak", { percentile = { 5 } }) end, "did you mean percentiles?", 1, true)
    local bad = study { -1 }
    assert.error_matches(function() bad:stats("peak") end, "no finite value", 1, true)
  end)
end)

describe("study:plot", function()
  local st = study { 10, 15, 20, 25, 30, 40, 50 }
  it("draws a histogram and a scatter of an output against an input", function()
    local dir = helpers.tmpdir()
    local h = dir .. "/hist.svg"
    assert.are.equal(h, st:plot(h, { hist = "peak", bins = 5 }))
    local svg = helpers.read(h)
    assert.truthy(svg:find("runs per bin", 1, true))
    local sc = dir .. "/scatter.svg"
    assert.are.equal(sc, st:plot(sc, { x = "valve.bandwidth_hz", y = "peak" }))
    assert.truthy(helpers.read(sc):find("peak against valve.bandwidth_hz: 7 runs", 1, true))
    assert.error_matches(function() st:plot(h, { hist = "peak", x = "peak" }) end, "not both", 1, true)
    assert.error_matches(function() st:plot(h, { hist = "peak", bins = 0 }) end, "bins", 1, true)
  end)
end)

describe("progress = true", function()
  local script = [[
local hyd = require "hyd"
local bw = {}
for i = 1, 40 do bw[i] = 10 + i end
hyd.sweep { params = hyd.presets.tm101644(), vary = { ["valve.bandwidth_hz"] = bw },
  command = 0.3 * hyd.signal.step(0.01), t_end = 0.02, outputs = { peak = "max:xg" },
  workers = 1, chunk = 7, progress = %s }
]]
  it("prints a line per ~10 %% to stderr that is not a terminal, none by default", function()
    local r = helpers.hydlua { "-e", script:format("true") }
    assert.are.equal(0, r.code, r.stderr)
    local lines, last = {}, -1
    for l in r.stderr:gmatch("[^\n]+") do
      local pct = tonumber(l:match("^hyd%.sweep: %d+/40 runs %((%d+) %%%)"))
      assert.truthy(pct, l)
      assert.is_true(pct > last, "each tenth once, in order")
      last = pct
      lines[#lines + 1] = l
    end
    assert.is_nil(r.stderr:find("\r", 1, true))
    assert.are.equal(100, last)
    assert.is_true(#lines >= 2 and #lines <= 11)
    local quiet = helpers.hydlua { "-e", script:format("nil") }
    assert.are.equal(0, quiet.code, quiet.stderr)
    assert.are.equal("", quiet.stderr)
  end)
end)
