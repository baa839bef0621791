-- scripts/pump_relief.lua: the paper's actuator fed by a 12 gpm fixed-displacement
-- pump through a 20 in^3 pressure line with a relief valve (supply.kind = "pump",
-- src/model/pump.c) instead of the 5 gal accumulator. The 30 % step asks for
-- about 14.5 gpm: more than the pump gives, so the node pressure falls while the
-- valve is open and the relief shuts; when the valve closes the pump refills the
-- line, the relief cracks at 3000 psig and holds the node near its 3200 psig
-- full-flow point. Copy it and put your own pump and relief below.
--   hydlua scripts/pump_relief.lua [--t-end 1.0] [--out DIR] [--no-plot]
local hyd = require("hyd")
local S = hyd.signal
local opts = hyd.scenario.args(arg)

local p = hyd.presets.tm101644{ variant = opts.variant }
p.supply.kind = "pump"
p.pump.flow = 12.0                 -- gpm (or flow = 0 with displacement, speed_rpm)
p.pump.node_volume = 20.0          -- in^3 of oil between pump and valve
p.relief.crack_pressure = 3000.0   -- psig
p.relief.full_flow_pressure = 3200.0

local command = 0.3 * (S.step(0.2) - S.step(0.7))          -- case 1's step
local run = hyd.system(p):simulate{ command = command, t_end = opts.t_end or 1.0, output_dt = 1e-3 }

local figure = hyd.figures.tm101644("a 30 % Step Command")
figure.title = "Pump and Relief Valve Supply, 30 % Step Command to Servovalve"
table.insert(figure.panels, { title = "(f) Pump, Relief and Valve Flows (gpm) and Node Pressure (psig)",
  left = { "qpumpg", "qreliefg", "qsupg" }, right = { "pnode" } })
hyd.scenario.report(run, "pump_relief", opts, figure)

-- The relief's story: when it was passing flow, and the node's extremes.
local t, qr = run:get("t"), run:get("qrelief")
local shut, reopen
for i = 2, #t do
  if not shut and qr[i - 1] > 0 and qr[i] == 0 then shut = t[i] end
  if shut and not reopen and qr[i - 1] == 0 and qr[i] > 0 then reopen = t[i] end
end
local pmin, tmin = run:min("pnode")
io.write(string.format("  node pressure       %8.1f psig min at t = %.3f s, %8.1f psig at the end\n",
  pmin, tmin, run:at(t[#t], "pnode")))
io.write(string.format("  relief shut at      %8.3f s, cracked again at %.3f s\n", shut or -1, reopen or -1))
io.write(string.format("  pump %5.2f gpm; peak valve draw %5.2f gpm\n", run:max("qpumpg"), run:max("qsupg")))
