-- scripts/position_servo.lua: the controller the listing leaves a hole for
-- ("SERVOVALVE CONTROLLER MAY BE ADDED HERE"): a digital PID position loop at
-- 1 kHz that lifts the paper's load (Table I: 2,050 lb) 8 in, from the lower stop
-- at 0.5 in to 8.5 in, on a reference step at 0.1 s, and holds it there.
--   hydlua scripts/position_servo.lua [--variant listing] [--t-end 6] [--out DIR] [--no-plot]
-- Writes DIR/position_servo.csv and DIR/position_servo.png (x and ref; the valve
-- command; the pressures) and prints rise time, overshoot, settling time and the
-- steady-state error beside the bounds the valve's overlap and the friction set.
--
-- Gains. The paper's linearisation (eq. 25, zero overlap) gives a velocity gain of
-- ~79 in/s per unit opening and a hydraulic mode at 103 rad/s with 5 % damping;
-- kp = 0.45 /in puts the loop's crossover near 35 1/s, which the nonlinear valve
-- (its pressure-flow damping at large openings) and friction keep stable; at
-- kp >= 0.5 with a ramp reference, or kd >= 0.005 s/in, the loop settles into an
-- oscillation of about +-0.1 in instead. ki = 0.6 /(in s) removes the overlap's
-- error (below) within ~4 s; kd is small: the derivative acts on the measured
-- position, and the sampled derivative excites the hydraulic mode.
--
-- The bounds. The valve passes no flow while |yv| <= DBAND = 0.02 (2 % overlap)
-- and, with Table I's zero piston leakage, the chambers are then sealed and the
-- piston cannot move. At rest yv = u, so a proportional loop rests anywhere with
-- |kp e| <= DBAND: it cannot correct an error below dband/kp = 0.044 in. The
-- integrator removes that: at rest u keeps moving (ki e), reopens the valve,
-- pressure builds until the net force passes the stick force FSTK, the piston
-- slips and sticks again, and the error falls in steps. A slip releases the
-- friction drop FSTK - FCOL = 25 lbf on the hydraulic spring
-- K_h = B (Acap^2/Vcap + Arod^2/Vrod) = 5.6e4 lbf/in at x = 8.5 in, so it moves
-- the piston about 2 (FSTK - FCOL)/K_h = 0.9e-3 in; once the error is below one
-- slip the next one overshoots, and the loop ends in a slow stick-slip limit
-- cycle with |e| below that (period ~ 2 DBAND/(ki |e|): many seconds).
local hyd = require("hyd")
local S = hyd.signal
local opts = hyd.scenario.args(arg)

local params = hyd.presets.tm101644{ variant = opts.variant }
local sys = hyd.system(params)
local x0, x1, t_step = 0.5, 8.5, 0.1
local reference = x0 + (x1 - x0) * S.step(t_step)
local pid = hyd.controller.pid{ kp = 0.45, ki = 0.6, kd = 0.001, rate_hz = 1000 }
local run = sys:simulate{ reference = reference, controller = pid,
                          t_end = opts.t_end or 6.0, output_dt = 1e-3 }

hyd.core.mkdir_p(opts.out)
local csv = opts.out .. "/position_servo.csv"
assert(run:write_csv(csv))

local info = hyd.controller.step_info(run, { from = x0, to = x1, t0 = t_step, band = 0.01 })
local d = sys:derived()
local a = params.actuator
local vcap, vrod = d.acap * x1, d.arod * (a.length - x1)
local k_h = params.fluid.bulk_modulus * (d.acap ^ 2 / vcap + d.arod ^ 2 / vrod)
local slip = 2 * (a.stick_force - a.coulomb) / k_h
local st = run.stats
local function ms(v) return v and string.format("%7.1f ms", 1000 * v) or "   (none)" end
io.write(table.concat({
  string.format("position_servo on tm101644 (%s): %s, %.0f lb lifted %.1f in%s", opts.variant,
    tostring(pid), a.weight_piston + a.weight_load, x1 - x0,
    run.status == "ok" and "" or ("  ** " .. run.status .. ": " .. tostring(run.message))),
  string.format("  rise time (10-90 %%)   %s", ms(info.rise_time)),
  string.format("  overshoot            %8.2f %%   (peak %.4f in at t = %.3f s)",
    100 * info.overshoot, info.peak, info.t_peak),
  string.format("  settling time (1 %%)   %s after the step", ms(info.settling_time)),
  string.format("  steady-state error   %+10.2e in at t = %.2f s (max |e| %.2e in over the last 0.5 s)",
    info.ss_error, run:get("t")[#run], info.tail_error),
  string.format("  bounds               dband/kp = %.4f in (P alone); one stick-slip 2(fstk - fcol)/K_h = %.2e in",
    params.valve.deadband / pid.kp, slip),
  string.format("  solver: %d steps, %d RHS evaluations, %d controller samples, %d events, %d restarts",
    st.steps, st.rhs_evals, st.samples, st.events, st.restarts),
}, "\n"), "\n")

local wrote = { csv }
if opts.plot then
  local png = opts.out .. "/position_servo.png"
  local layout = {
    title = "Position servo: PID lifting the TM-101644 load 8 in",
    panels = {
      { title = "Piston position (X) and reference (REF)", left = { "x", "ref" } },
      { title = "Servovalve command (YCMD, the controller output) and spool position (YV)",
        left = { "ycmd", "yv" } },
      { title = "Cap and rod pressures (PCAP, PROD) and supply pressure (PACC)",
        left = { "pcap", "prod", "pacc" } },
    },
  }
  local ok, err = hyd.plot.run(run, png, layout)
  if not ok then io.write("  wrote ", csv, "\n"); error(err, 0) end
  wrote[#wrote + 1] = png
end
io.write("  wrote ", table.concat(wrote, ", "), "\n")
if run.status ~= "ok" then error("position_servo: " .. tostring(run.message), 0) end
