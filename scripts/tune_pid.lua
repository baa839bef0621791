-- scripts/tune_pid.lua: the gains of the position servo (scripts/position_servo.lua:
-- a 1 kHz PID lifting the Table I load 8 in, from 0.5 to 8.5 in, on a reference step
-- at 0.1 s) that minimise the integral of squared error, ISE = int (ref - x)^2 dt,
-- with an overshoot of at most 2 %, by hyd.optimize (NLopt's COBYLA: the overshoot
-- limit is its inequality constraint) over the paths controller.kp, controller.ki
-- and controller.kd, starting from position_servo.lua's hand-tuned gains.
--   hydlua scripts/tune_pid.lua [--t-end 2] [--out DIR] [--no-plot]
-- Writes DIR/tune_pid.csv (the tuned run) and DIR/tune_pid.png (hand-tuned and
-- tuned x, valve command), prints both gain sets with their ISE and overshoot, and
-- exits with an error unless the tuned gains meet the limit with a lower ISE (the
-- scenario test relies on that).
--
-- What to expect: for most of the 8 in move the error is large and the controller
-- output is clamped at full opening (u = 1), so the piston slews at the valve's
-- flow limit whatever the gains; the ISE of that slew is fixed by the hardware.
-- The gains shape only the approach to 8.5 in (how late the valve closes, how
-- much it overshoots, how the integrator brings the overlap's error in), so the
-- reduction is a small part of the total: the rest would need a bigger valve.
local hyd = require("hyd")
local S = hyd.signal
local opts = hyd.scenario.args(arg)
local fmt = string.format

local x0, x1, t_step = 0.5, 8.5, 0.1
local reference = x0 + (x1 - x0) * S.step(t_step)
local t_end, output_dt = opts.t_end or 2.0, 1e-3
local hand = hyd.controller.pid{ kp = 0.45, ki = 0.6, kd = 0.001, rate_hz = 1000 }   -- position_servo.lua
local limit = 0.02

-- ISE from the samples (trapezoids), and the overshoot of the step as step_info measures it
local function ise(run)
  local t, x, r = run:get("t"), run:get("x"), run:get("ref")
  local s = 0
  for i = 2, #t do
    local e0, e1 = r[i - 1] - x[i - 1], r[i] - x[i]
    s = s + 0.5 * (e0 * e0 + e1 * e1) * (t[i] - t[i - 1])
  end
  return s
end
local function overshoot(run)
  return hyd.controller.step_info(run, { from = x0, to = x1, t0 = t_step }).overshoot
end

local params = hyd.presets.tm101644()
local sys = hyd.system(params)
local hand_run = sys:simulate{ reference = reference, controller = hand, t_end = t_end, output_dt = output_dt }
assert(hand_run.status == "ok", hand_run.message)

local res = hyd.optimize{
  paths = { "controller.kp", "controller.ki", "controller.kd" },
  params = params, reference = reference, controller = hand, t_end = t_end, output_dt = output_dt,
  method = "cobyla", x0 = { hand.kp, hand.ki, hand.kd }, lo = { 0.1, 0, 0 }, hi = { 1.2, 3, 0.005 },
  step = { 0.05, 0.1, 0.0005 }, xtol = 1e-3, max_evals = 120,
  f = function(run) return ise(run) end,
  constraints = { function(run) return overshoot(run) - limit end },
}
local tuned = res.run

local rows = {
  fmt("tune_pid: ISE of the 8 in lift over %.3g s, overshoot <= %.0f %%; hyd.optimize (cobyla): %s, %d runs",
    t_end, 100 * limit, res.message, res.evals),
  fmt("  %-12s %8s %8s %9s %12s %10s", "gains", "kp", "ki", "kd", "ISE [in^2 s]", "overshoot"),
}
local function line(name, c, run)
  return fmt("  %-12s %8.4f %8.4f %9.6f %12.6f %9.3f %%", name, c.kp, c.ki, c.kd, ise(run), 100 * overshoot(run))
end
rows[#rows + 1] = line("hand-tuned", hand, hand_run)
rows[#rows + 1] = line("tuned", res.controller, tuned)
local gain = ise(hand_run) - ise(tuned)
rows[#rows + 1] = fmt("  ISE lower by %.4g in^2 s (%.2f %%)", gain, 100 * gain / ise(hand_run))
io.write(table.concat(rows, "\n"), "\n")

hyd.core.mkdir_p(opts.out)
local csv = opts.out .. "/tune_pid.csv"
assert(tuned:write_csv(csv))
local wrote = { csv }
if opts.plot then
  local png = opts.out .. "/tune_pid.png"
  local layout = { title = "tune_pid: hand-tuned and tuned PID lifting the TM-101644 load 8 in",
    panels = { { title = "Piston position (X) and reference (REF)", left = { "x", "ref" } },
      { title = "Servovalve command (U, the controller output)", left = { "u" } } } }
  local ok, err = hyd.plot.runs(png, layout, { hand_run, tuned }, { labels = { "hand-tuned", "tuned" } })
  if not ok then io.write("  wrote ", csv, "\n"); error(err, 0) end
  wrote[#wrote + 1] = png
end
io.write("  wrote ", table.concat(wrote, ", "), "\n")
if overshoot(tuned) > limit then error(fmt("tune_pid: the tuned overshoot %.4g exceeds %g", overshoot(tuned), limit), 0) end
if ise(tuned) >= ise(hand_run) then error("tune_pid: the tuned ISE is not lower than the hand-tuned one", 0) end
