-- figure_doc_fixes_spec.lua: issue 18's figure and doc fixes: psig for gauge
-- pressures (column table, CSV headers, figures), legends, the x label, log axes,
-- the Bode figure, step_info's docs, the "did you mean" distance, the valve.tau /
-- bandwidth_hz message and hydlua's report of a usage error.
local helpers = require("helpers")
local hyd = require("hyd")
local plot = require("hyd.plot")

local function fake_run(cols)
  local names = {}
  for k in pairs(cols) do names[#names + 1] = k end
  table.sort(names)
  return {
    columns = function() return names end,
    get = function(_, n) return cols[n] end,
    unit = function() return "-" end,
  }
end

local function count(s, needle)
  local n, i = 0, 1
  while true do
    local j = s:find(needle, i, true)
    if not j then return n end
    n, i = n + 1, j + 1
  end
end

describe("gauge pressures", function()
  it("are psig in the column table, the state table and a run's CSV header", function()
    local gauge = 0
    for _, c in ipairs(hyd.column_table) do
      if c.meaning:find("gauge", 1, true) then
        gauge = gauge + 1
        assert.are.equal("psig", c.unit, c.name)
      end
      assert.are_not.equal("psi", c.unit, c.name)
    end
    assert.is_true(gauge >= 3)
    for _, s in ipairs(hyd.states) do
      if s.meaning:find("gauge", 1, true) then assert.are.equal("psig", s.unit, s.name) end
    end
    local run = hyd.system(hyd.presets.tm101644()):simulate{ command = 0.1 * hyd.signal.step(0),
      t_end = 0.01 }
    local path = helpers.tmpdir() .. "/r.csv"
    assert(run:write_csv(path))
    local header = helpers.read(path):match("^[^\n]*")
    for _, n in ipairs { "pcap", "prod", "pacc" } do
      assert.truthy(header:find(n .. " [psig]", 1, true), header)
    end
    assert.are.equal("psig", run:unit("pcap"))
  end)
end)

describe("hyd.plot's script", function()
  local t = { 0, 1, 2 }
  local run = fake_run { t = t, a = { 1, 2, 3 }, b = { 3, 2, 1 } }

  it("names no axis in the key when a panel has one y axis, both when it has two", function()
    local one = plot.script("x.png", { panels = { { left = { "a", "b" } } } }, { run })
    assert.is_nil(one:find("(left)", 1, true))
    local two = plot.script("x.png", { panels = { { left = { "a" }, right = { "b" } } } }, { run })
    assert.truthy(two:find("'a (left)'", 1, true))
    assert.truthy(two:find("'b (right)'", 1, true))
  end)

  it("labels the shared x axis once, under the bottom panel, with the key above the plots", function()
    local s = plot.script("x.png", { panels = { { left = { "a" } }, { left = { "b" } },
      { left = { "a" } } } }, { run })
    assert.are.equal(1, count(s, "set xlabel 't ["))
    assert.is_true(s:find("set xlabel 't [", 1, true) > s:find("# panel 3", 1, true))
    assert.is_nil(s:find("set key below", 1, true))
    assert.truthy(s:find("set key tmargin", 1, true))
  end)

  it("gives a log x axis 1-2-5 ticks over the data's range, minor ticks, and markers on request", function()
    local f = fake_run { t = { 5, 10, 25, 50, 100, 200 }, a = { 1, 2, 3, 4, 5, 6 } }
    local s = plot.script("x.svg", { logx = true, points = true, panels = { { left = { "a" } } } }, { f })
    for _, v in ipairs { "'5'", "'10'", "'20'", "'50'", "'100'", "'200'" } do
      assert.truthy(s:find(v, 1, true), v)
    end
    assert.truthy(s:find("set mxtics 10", 1, true))
    assert.truthy(s:find("with linespoints", 1, true))
    local plain = plot.script("x.svg", { panels = { { left = { "a" } } } }, { f })
    assert.is_nil(plain:find("linespoints", 1, true))
    assert.error_matches(function() plot.script("x.svg", { points = 1, panels = { { left = { "a" } } } }, { f }) end,
      "layout.points: expected a boolean", 1, true)
  end)

  it("scripts/valve_study.lua marks its points on a log axis", function()
    local src = helpers.read(helpers.path("scripts/valve_study.lua"))
    assert.truthy(src:find("logx = true", 1, true))
    assert.truthy(src:find("points = true", 1, true))
  end)
end)

describe("the Bode figure", function()
  local sys = hyd.system(hyd.presets.tm101644())
  local lin = sys:linearize{ x = 8.5, paper_assumptions = true }

  it("stacks magnitude in dB over phase in degrees, two panels per output, on a log axis", function()
    local path = helpers.tmpdir() .. "/bode.svg"
    assert.are.equal(path, lin:plot_bode(path, { outputs = { "x" } }))
    local svg = helpers.read(path)
    assert.truthy(svg:find("magnitude [dB]", 1, true))
    assert.truthy(svg:find("phase [deg]", 1, true))
    assert.truthy(svg:find("x / ycmd: magnitude", 1, true))
    assert.truthy(svg:find("x / ycmd: phase", 1, true))
  end)

  it("resolves each resonance: its default frequencies find the peak within 0.05 dB", function()
    local modes = 0
    for _, p in ipairs(lin.poles) do
      local wn = math.sqrt(p.re ^ 2 + p.im ^ 2)
      local zeta = -p.re / wn
      if p.im > 0 and zeta < 0.5 then
        modes = modes + 1
        local fn = wn / (2 * math.pi)
        -- the true peak: a fine grid over fn (1 +- 3 zeta)
        local fine = {}
        for k = -400, 400 do fine[#fine + 1] = fn * (1 + 3 * zeta * k / 400) end
        local truth = -math.huge
        for _, m in ipairs(lin:bode(fine).x.mag_db) do truth = math.max(truth, m) end
        local function peak(freqs)
          local best = -math.huge
          local b = lin:bode(freqs)
          for i, f in ipairs(freqs) do
            if f > fn * (1 - 3 * zeta) and f < fn * (1 + 3 * zeta) then best = math.max(best, b.x.mag_db[i]) end
          end
          return best
        end
        assert.is_true(truth - peak(lin:bode_freqs()) < 0.05)
      end
    end
    assert.is_true(modes >= 1)
  end)
end)

describe("hyd.controller.step_info's documentation", function()
  it("names every option and every result in README.md", function()
    local readme = helpers.read(helpers.path("README.md"))
    local sec = readme:match("`hyd%.controller%.step_info%(run, opts%)`(.-)\n%- ")
    assert.truthy(sec, "README has no step_info paragraph")
    for k in pairs(hyd.controller.step_info_options) do
      assert.truthy(sec:find("`" .. k .. "`", 1, true), "option " .. k)
    end
    local t, x = {}, {}
    for i = 0, 200 do t[#t + 1] = i * 0.01; x[#x + 1] = 1 - math.exp(-i * 0.05) * math.cos(i * 0.1) end
    local info = hyd.controller.step_info(fake_run { t = t, x = x }, { from = 0, to = 1, t0 = 0 })
    local n = 0
    for k in pairs(info) do
      n = n + 1
      assert.truthy(sec:find("`" .. k .. "`", 1, true), "result " .. k)
    end
    assert.is_true(n >= 9)
    assert.truthy(readme:find("`hyd.controller.lua_pid{", 1, true))
  end)
end)

describe("parameter messages", function()
  local p = hyd.presets.tm101644()

  it("suggest a name only within a small edit distance", function()
    local function msg(o) local ok, e = pcall(hyd.merge, p, o); assert.is_false(ok); return e end
    assert.is_nil(msg { actuator = { force = 1 } }:find("did you mean", 1, true))
    assert.truthy(msg { actuator = { broe = 1 } }:find("did you mean actuator.bore?", 1, true))
    assert.truthy(msg { valve = { bore = 1 } }:find("did you mean actuator.bore?", 1, true))
  end)

  it("say which of valve.tau and valve.bandwidth_hz to clear, and that hyd.merge exists", function()
    local q = hyd.presets.tm101644()
    q.valve.tau = 0.01
    local ok, e = pcall(hyd.system, q)
    assert.is_false(ok)
    assert.truthy(e:find("set valve.bandwidth_hz = nil to keep valve.tau", 1, true), e)
    assert.truthy(e:find("hyd.merge", 1, true), e)
    assert.is_nil(hyd.merge(p, { valve = { tau = 0.01 } }).valve.bandwidth_hz)
  end)

  it("hydlua reports sys:linearize{ ycmd = 0.1 } in one clear line, without a traceback", function()
    local r = helpers.hydlua { "-e",
      'local hyd = require "hyd"; hyd.system(hyd.presets.tm101644()):linearize{ ycmd = 0.1 }' }
    assert.are.equal(1, r.code)
    assert.matches("^hydlua: linearize: x %(the operating position, in%) must be a number, got nil\n$", r.stderr)
  end)
end)
