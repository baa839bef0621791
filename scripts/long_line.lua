-- scripts/long_line.lua: the paper's three cases with a 20 ft pressure line
-- between the accumulator and the servovalve, given as 8 lumped segments
-- (piping.supply = { length, diameter, segments }, src/model/line.c, docs/MODEL.md
-- section 13), against the listing's lumped loss K Q|Q| (KQSUP = 0.0125). The
-- line's oil must be accelerated and compressed: when the valve opens the
-- pressure at its supply port dips and rings at the line's quarter-wave
-- frequency c/(4L) (37 Hz for 240 in), when it closes the column of oil hammers
-- into it. Copy it and put your own line below.
--   hydlua scripts/long_line.lua [--variant listing] [--out DIR] [--no-plot]
-- writes DIR/long_line.csv (case 1 with the line), DIR/long_line_caseN.csv and
-- DIR/long_line.png (case 1, both supplies overlaid), DIR/long_line_port.png (the
-- line's valve end).
local hyd = require("hyd")
local opts = hyd.scenario.args(arg)

local LINE = { length = 240.0, diameter = 0.5, segments = 8 }   -- in, in, -

local function system(with_line)
  local p = hyd.presets.tm101644{ variant = opts.variant }
  if with_line then p.piping.supply = LINE end
  return hyd.system(p)
end
local lumped, long = system(false), system(true)

local p = hyd.presets.tm101644{ variant = opts.variant }
local c = math.sqrt(p.fluid.bulk_modulus / p.fluid.density)
io.write(string.format("long_line on tm101644 (%s): a %g in (%g ft), %g in line in %d segments;"
  .. " c = %.0f in/s, c/(4L) = %.1f Hz\n", opts.variant, LINE.length, LINE.length / 12,
  LINE.diameter, LINE.segments, c, c / (4 * LINE.length)))
io.write(string.format("  %-6s %-7s %8s %8s %8s %9s %9s %9s %7s\n", "case", "supply", "qcapg+",
  "xg+", "xg-", "x end", "psrvp-", "psrvp+", "steps"))

hyd.core.mkdir_p(opts.out)
local first
for k, case in ipairs(hyd.presets.tm101644_cases()) do
  local t_end = opts.t_end or case.t_end
  local runs = {}
  for i, sys in ipairs { lumped, long } do
    local run = sys:simulate{ command = case.command, t_end = t_end, output_dt = 1e-3 }
    if run.status ~= "ok" then error(case.name .. ": " .. tostring(run.message), 0) end
    runs[i] = run
    -- the valve's port pressures are columns of a run with a segmented line only
    local port = i == 2 and string.format("%9.1f %9.1f", run:min("psrvp"), run:max("psrvp"))
      or string.format("%9s %9s", "-", "-")
    io.write(string.format("  %-6s %-7s %8.2f %8.3f %8.3f %9.4f %s %7d\n", case.name,
      i == 1 and "lumped" or "line", run:max("qcapg"), run:max("xg"), run:min("xg"),
      run:at(t_end, "x"), port, run.stats.steps))
  end
  assert(runs[2]:write_csv(opts.out .. "/long_line_" .. case.name .. ".csv"))
  if k == 1 then first = runs end
end
assert(first[2]:write_csv(opts.out .. "/long_line.csv"))

if opts.plot then
  local layout = {
    title = "Case 1 (30 % Step) with a 20 ft Pressure Line (8 Segments) vs the Lumped Loss",
    panels = {
      { title = "(a) Actuator Position (X), in", left = { "x" } },
      { title = "(b) Actuator Acceleration (XG), g", left = { "xg" } },
      { title = "(c) Accumulator Pressure (PACC), psig", left = { "pacc" } },
      { title = "(d) Supply Flow out of the Accumulator (QSUPG), gpm", left = { "qsupg" } },
    },
  }
  local png = opts.out .. "/long_line.png"
  local ok, err = hyd.plot.runs(png, layout, first, { labels = { "lumped K Q|Q|", "20 ft line" } })
  if not ok then error(err, 0) end
  -- the line's valve end: the water hammer at the supply port, with the accumulator
  local port = opts.out .. "/long_line_port.png"
  ok, err = hyd.plot.run(first[2], port, { title = "Case 1, 20 ft Line: Pressure at the Valve's Supply Port",
    panels = { { title = "Supply Port (PSRVP) and Accumulator (PACC) Pressure, psig", left = { "psrvp", "pacc" } },
      { title = "Supply Flow out of the Accumulator (QSUPG), gpm", left = { "qsupg" } } } })
  if not ok then error(err, 0) end
  io.write("  wrote " .. opts.out .. "/long_line.csv, " .. png .. ", " .. port .. "\n")
end
