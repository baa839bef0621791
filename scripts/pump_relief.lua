-- scripts/pump_relief.lua: the paper's actuator fed by a 12 gpm fixed-displacement
-- pump into a 20 in^3 pressure line with a relief valve and the paper's 5 gal
-- accumulator on it (supply.kind = "pump", pump.accumulator = "node",
-- src/model/pump.c), charged to 2900 psig at t = 0. The pump charges it until the
-- 30 % step at 0.2 s asks for about 14.4 gpm, more than the pump gives: the
-- accumulator covers the difference and the node pressure sags (2954 -> 2931
-- psig); after the valve closes at 0.7 s the pump recharges it, the relief cracks
-- at 3000 psig and the node creeps towards the 3200 psig full-flow point. Copy it
-- and put your own pump, relief and accumulator below (pump.accumulator = "none":
-- the line alone, far stiffer).
--   hydlua scripts/pump_relief.lua [--t-end 3.0] [--out DIR] [--no-plot]
local hyd = require("hyd")
local S = hyd.signal
local opts = hyd.scenario.args(arg)

local p = hyd.presets.tm101644{ variant = opts.variant }
p.supply.kind = "pump"
p.pump.flow = 12.0                 -- gpm (or flow = 0 with displacement, speed_rpm)
p.pump.node_volume = 20.0          -- in^3 of oil between pump and valve
p.pump.accumulator = "node"        -- the accumulator.* gas accumulator on that line
p.supply.pressure = 2900.0         -- psig at t = 0, below crack: the pump charges first
p.relief.crack_pressure = 3000.0   -- psig
p.relief.full_flow_pressure = 3200.0

local command = 0.3 * (S.step(0.2) - S.step(0.7))          -- case 1's step
local run = hyd.system(p):simulate{ command = command, t_end = opts.t_end or 3.0, output_dt = 1e-3 }

local figure = hyd.figures.tm101644("a 30 % Step Command")
figure.title = "Pump and Relief Valve Supply, 30 % Step Command to Servovalve"
table.insert(figure.panels, { title = "(f) Pump, Relief and Valve Flows (gpm) and Node Pressure (psig)",
  left = { "qpumpg", "qreliefg", "qsupg" }, right = { "pnode" } })
hyd.scenario.report(run, "pump_relief", opts, figure)

-- The relief's story: when it opened and shut, and the node's extremes.
local t, qr = run:get("t"), run:get("qrelief")
local changes = {}
for i = 2, #t do
  if (qr[i - 1] > 0) ~= (qr[i] > 0) then
    changes[#changes + 1] = string.format("%s at %.3f s", qr[i] > 0 and "cracked" or "shut", t[i])
  end
end
local pmin, tmin = run:min("pnode")
io.write(string.format("  node pressure       %8.1f psig min at t = %.3f s, %8.1f psig at the end\n",
  pmin, tmin, run:at(t[#t], "pnode")))
io.write("  relief              " .. (#changes > 0 and table.concat(changes, ", ") or "never opened") .. "\n")
io.write(string.format("  pump %5.2f gpm; peak valve draw %5.2f gpm\n", run:max("qpumpg"), run:max("qsupg")))
