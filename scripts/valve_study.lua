-- scripts/valve_study.lua: which servovalve and accumulator for case 1? Peak
-- acceleration and the residual oscillation after the valve closes, against the
-- valve's bandwidth and the accumulator's volume: a 4 x 4 sweep of TM-101644's
-- case 1 (30 % step at 0.2 s, back to neutral at 0.7 s) on every core.
--   hydlua scripts/valve_study.lua [--workers N] [--out DIR] [--no-plot]
--   hydlua scripts/valve_study.lua --shard K/N       (one slice: DIR/valve_study.shard-K-of-N.csv)
--   hydlua scripts/valve_study.lua --merge FILES...  (join the slices, then table and figure)
-- Writes DIR/valve_study.csv and DIR/valve_study.png (DIR = out).
local hyd = require("hyd")
local sweep = require("hyd.sweep")

local USAGE = "usage: hydlua scripts/valve_study.lua [--workers N] [--out DIR] [--no-plot] "
  .. "[--shard K/N | --merge FILES...]"
local opts = sweep.args(arg, USAGE)

local case = hyd.presets.tm101644_cases()[1]
local bandwidths = { 10, 25, 50, 100 }       -- Hz; Table I's valve is 25 Hz
local volumes = { 1, 2, 5, 10 }              -- gal; Table I's accumulator is 5 gal
-- The residual oscillation: the ringing at the hydraulic natural frequency that
-- section 4.1 describes, measured from 0.1 s after the valve is back at neutral.
local t_res = case.t_close + 0.1

local csv = opts.out .. "/valve_study.csv"
local st
if opts.merge then
  hyd.core.mkdir_p(opts.out)
  st = sweep.merge(opts.merge, csv)
else
  st = sweep{
    params = hyd.presets.tm101644(),
    vary = { { "accumulator.volume", volumes }, { "valve.bandwidth_hz", bandwidths } },
    command = case.command, t_end = case.t_end, output_dt = 1e-3,
    outputs = {
      { "xg_max", "max:xg" },                                   -- g, while opening
      { "xg_min", "min:xg" },                                   -- g, while closing
      { "res_xg", string.format("ptp:xg:%g:%g", t_res, case.t_end) },   -- g peak to peak
      { "res_x", string.format("ptp:x:%g:%g", t_res, case.t_end) },     -- in peak to peak
      { "x_end", "final:x" },
    },
    workers = opts.workers, shard = opts.shard,
  }
  hyd.core.mkdir_p(opts.out)
  csv = sweep.shard_path(csv, opts.shard)
  assert(st:write_csv(csv))
end

if opts.shard then
  print(string.format("valve_study shard %d/%d: %d of %d runs (%d failed) on %d worker(s) in %.2f s; wrote %s",
    opts.shard[1], opts.shard[2], #st, st.total, st.failed, st.workers, st.elapsed, csv))
  if st.failed > 0 then error(string.format("valve_study: %d run(s) failed (see %s)", st.failed, csv), 0) end
  return
end

-- The table: one line per bandwidth, one column pair per volume.
local lines = { string.format("valve_study: case 1 against valve bandwidth and accumulator volume (%d runs%s)",
  #st, st.workers and string.format(", %d worker(s), %.2f s", st.workers, st.elapsed) or "") }
local head1, head2 = { "  bandwidth" }, { "           " }
for _, v in ipairs(volumes) do
  head1[#head1 + 1] = string.format("%18s", string.format("%g gal", v))
  head2[#head2 + 1] = string.format("  %7s %8s", "peak g", "resid g")
end
lines[#lines + 1] = table.concat(head1)
lines[#lines + 1] = table.concat(head2)
for _, bw in ipairs(bandwidths) do
  local cells = { string.format("  %6g Hz", bw) }
  for _, v in ipairs(volumes) do
    local r = st:where({ ["valve.bandwidth_hz"] = bw, ["accumulator.volume"] = v }).rows[1]
    if r and r.status == "ok" then
      local peak = r.xg_max >= -r.xg_min and r.xg_max or r.xg_min
      cells[#cells + 1] = string.format("  %+7.2f %8.2f", peak, r.res_xg)
    else
      cells[#cells + 1] = string.format("%18s", r and "failed" or "missing")
    end
  end
  lines[#lines + 1] = table.concat(cells)
end
lines[#lines + 1] = string.format("  peak g: the largest |acceleration| (sign kept); resid g: peak-to-peak acceleration from t = %g s", t_res)

local wrote, plot_err = { csv }, nil
if opts.plot then
  local png = opts.out .. "/valve_study.png"
  local series, labels = {}, {}
  for _, v in ipairs(volumes) do
    series[#series + 1] = st:where { ["accumulator.volume"] = v }
    labels[#labels + 1] = string.format("%g gal accumulator", v)
  end
  local layout = {
    title = "TM-101644 case 1: valve bandwidth and accumulator volume",
    x = "valve.bandwidth_hz", x_label = "valve bandwidth [Hz]", logx = true, points = true,
    panels = {
      { title = "peak acceleration", left = { "xg_max" }, left_label = "max xg [g]" },
      { title = "peak deceleration", left = { "xg_min" }, left_label = "min xg [g]" },
      { title = string.format("residual oscillation, t >= %g s", t_res), left = { "res_xg" },
        left_label = "peak-to-peak xg [g]" },
    },
  }
  local ok, err = hyd.plot.runs(png, layout, series, { labels = labels })
  if ok then wrote[#wrote + 1] = png else plot_err = err end
end
lines[#lines + 1] = "  wrote " .. table.concat(wrote, ", ")
io.write(table.concat(lines, "\n"), "\n")
if plot_err then error(plot_err, 0) end
if st.failed > 0 then error(string.format("valve_study: %d run(s) failed (see %s)", st.failed, csv), 0) end
