-- scripts/horizontal_load.lua: a horizontal actuator (actuator.angle_deg = 0, so
-- no weight along the rod; the 2050 lb still has to be accelerated) extending
-- against a load profile measured in a test, given as a table of (time, force):
-- here an aerodynamic hinge load that builds up as the surface deflects, resisting
-- extension (negative: load_force is positive along +x, the extension). Copy it
-- and put your own profile in LOAD (a hyd.signal.table; its knots become solver
-- stop times), or make load_force a function of t.
--   hydlua scripts/horizontal_load.lua [--t-end 1.5] [--out DIR] [--no-plot]
local hyd = require("hyd")
local S = hyd.signal
local opts = hyd.scenario.args(arg)

local p = hyd.presets.tm101644{ variant = opts.variant }
p.actuator.angle_deg = 0                     -- horizontal: gravity is across the rod

-- time (s), force on the rod (lbf, + along +x): 0 until the valve opens, rising
-- to 1500 lbf against the motion as the surface deflects, then held
local LOAD = S.table{ { 0.0, 0 }, { 0.2, 0 }, { 0.5, -600 }, { 0.8, -1200 }, { 1.0, -1500 } }

local command = 0.3 * (S.step(0.2) - S.step(0.8))          -- 30 % open for 0.6 s
local run = hyd.system(p):simulate{ command = command, load_force = LOAD,
  t_end = opts.t_end or 1.5, output_dt = 1e-3 }

local figure = hyd.figures.tm101644("a 30 % Step Command")
figure.title = "Horizontal Actuator against a Rising Load, 30 % Step Command to Servovalve"
table.insert(figure.panels, { title = "(f) External Load Force (FLOAD) and Net Force (FTOTL)",
  left = { "fload" }, right = { "ftotl" } })
hyd.scenario.report(run, "horizontal_load", opts, figure)
-- The load the rod pushed against at its peak velocity.
local _, t_peak = run:max("xdot")
io.write(string.format("  load at peak velocity %8.1f lbf  at t = %.3f s\n",
  run:at(t_peak, "fload"), t_peak))
