-- scripts/rotary.lua: a hydraulic motor (actuator.kind = "rotary") spinning an
-- inertia up to speed against a load torque, fed by the paper's servovalve from a
-- constant-pressure supply. The motor is the paper's model with both areas = the
-- displacement, the mass -> the inertia, x -> the angle and force -> torque
-- (docs/MODEL.md section 11). Copy it and put your own motor in MOTOR, your load
-- in LOAD (lbf in, + along +theta: negative resists a forward spin; a
-- hyd.signal or a function of t).
--   hydlua scripts/rotary.lua [--t-end 1.0] [--out DIR] [--no-plot]
local hyd = require("hyd")
local S = hyd.signal
local opts = hyd.scenario.args(arg)

local p = hyd.presets.tm101644{ variant = opts.variant }
p.actuator.kind = "rotary"
p.supply.kind = "ideal"                       -- supply.pressure held constant
p.actuator.leakage = 0.01                     -- cross-port leakage, in^3/s per psi
-- ~6.3 in^3/rev (103 cm^3/rev) motor driving a flywheel
local MOTOR = { displacement = 1.0, inertia = 2.0, viscous = 1.0, coulomb = 20.0,
  stick_torque = 30.0, volume_a = 5.0, volume_b = 5.0, angle_min = 0.0, angle_max = 0.0,
  theta0 = 0.0 }
p.motor = MOTOR
-- a load torque that builds with the spin-up (a brake): from 0 at t = 0.1 s to
-- 800 lbf in against the spin at 0.5 s, then held (its corners are stop times)
local LOAD = -2000 * (S.ramp(0.1) - S.ramp(0.5))

local command = 0.5 * S.step(0.05)            -- valve half open at t = 0.05 s
local run = hyd.system(p):simulate{ command = command, load_torque = LOAD,
  t_end = opts.t_end or 1.0, output_dt = 1e-3 }

require("hyd.core").mkdir_p(opts.out)
local csv = opts.out .. "/rotary.csv"
local ok, err = run:write_csv(csv)
if not ok then error(err, 0) end

local D = MOTOR.displacement
local n = #run:get("t")
local function final(c) local v = run:get(c); return v[n] end
local w, dp, ql = final("omega"), final("pcap") - final("prod"), final("ql")
local wmax, twmax = run:max("omega")
local tmax, ttmax = run:max("torque")
local lines = {
  string.format("rotary on tm101644 (%s)%s", opts.variant,
    run.status == "ok" and "" or ("  ** " .. run.status .. ": " .. tostring(run.message))),
  string.format("  final speed         %8.2f rad/s = %7.1f rpm  at t = %.3f s", w, final("rpm"), final("t")),
  string.format("  peak speed          %8.2f rad/s             at t = %.3f s", wmax, twmax),
  string.format("  peak torque         %8.1f lbf in            at t = %.3f s", tmax, ttmax),
  string.format("  final load torque   %8.1f lbf in, hydraulic %.1f lbf in (dp %.1f psi)",
    final("fload"), final("torque"), dp),
  string.format("  flow / displacement %8.2f rad/s (port A flow %.2f in^3/s, leakage %.3f in^3/s)",
    (D * w + ql) / D, D * w + ql, ql),
  string.format("  turns               %8.2f rev", final("theta") / (2 * math.pi)),
}
local wrote = { csv }
local plot_err
if opts.plot then
  local png = opts.out .. "/rotary.png"
  local figure = { title = "Hydraulic Motor Spinning up against a Load Torque, 50 % Step Command",
    panels = {
      { title = "(a) Shaft Speed", left = { "rpm" } },
      { title = "(b) Port Pressures", left = { "pcap", "prod" } },
      { title = "(c) Hydraulic and Load Torque", left = { "torque", "fload" } },
    } }
  local pok, perr = require("hyd.plot").run(run, png, figure)
  if pok then wrote[#wrote + 1] = png else plot_err = perr end
end
lines[#lines + 1] = "  wrote " .. table.concat(wrote, ", ")
io.write(table.concat(lines, "\n"), "\n")
if plot_err then error(plot_err, 0) end
