-- figures_spec.lua: the figure entry points on real runs: run:plot with the paper's
-- layout, hyd.plot(path, layout, runs) comparing two runs, lin:plot_bode.
local helpers = require("helpers")
local hyd = require("hyd")

-- PNG IHDR: signature (8) + length (4) + "IHDR" (4), then width, height big-endian.
local function png_size(p)
  local f = assert(io.open(p, "rb"))
  local s = f:read(24)
  f:close()
  assert.equal("IHDR", s:sub(13, 16))
  return string.unpack(">I4I4", s, 17)
end

-- gnuplot's SVG wraps each series in <g id="gnuplot_plot_N<panel>">.
local function svg_groups(svg)
  local n = 0
  for _ in svg:gmatch('<g id="gnuplot_plot_%d+%a+"') do n = n + 1 end
  return n
end

local sys = hyd.system(hyd.presets.tm101644())
local case1 = hyd.presets.tm101644_cases()[1]

describe("run:plot", function()
  it("draws the paper's five panels by default", function()
    local run = sys:simulate{ command = case1.command, t_end = 1.0 }
    local path = helpers.tmpdir() .. "/case1.png"
    assert.are.equal(path, run:plot(path))
    local w, h = png_size(path)
    assert.are.equal(900, w)
    assert.are.equal(1500, h)
  end)
end)

describe("hyd.plot(path, layout, runs)", function()
  it("overlays runs: one series per run and variable", function()
    local a = sys:simulate{ command = case1.command, t_end = 1.0 }
    local p = hyd.presets.tm101644()
    p.valve.bandwidth_hz = 50
    local b = hyd.system(p):simulate{ command = case1.command, t_end = 1.0 }
    local path = helpers.tmpdir() .. "/compare.svg"
    local layout = { panels = { { left = { "x" }, right = { "xg" } } } }
    assert.are.equal(path, hyd.plot(path, layout, { a, b }, { labels = { "25 Hz", "50 Hz" } }))
    assert.are.equal(4, svg_groups(helpers.read(path)))
  end)
end)

describe("lin:plot_bode", function()
  it("draws magnitude and phase per output on a log frequency axis", function()
    local lin = sys:linearize{ x = 8.5, paper_assumptions = true }
    local path = helpers.tmpdir() .. "/bode.svg"
    assert.are.equal(path, lin:plot_bode(path, { outputs = { "x", "xdot", "pcap" } }))
    local svg = helpers.read(path)
    assert.are.equal(6, svg_groups(svg))
    assert.truthy(svg:find("f [Hz]", 1, true))
  end)

  it("rejects an unknown option", function()
    local lin = sys:linearize{ x = 8.5, paper_assumptions = true }
    assert.has_error(function() lin:plot_bode("x.svg", { bogus = 1 }) end)
  end)
end)
