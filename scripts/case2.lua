-- scripts/case2.lua: TM-101644 case 2 (Figure 4): a steep ramp command, 150 %/s
-- for 0.2 s, held at 30 % for 0.2 s, back to neutral at -150 %/s.
--   hydlua scripts/case2.lua [--variant listing] [--t-end 3] [--out DIR] [--no-plot]
local hyd = require("hyd")
local S = hyd.signal
local opts = hyd.scenario.args(arg)

local sys = hyd.system(hyd.presets.tm101644{ variant = opts.variant })
local command = 1.5 * (S.ramp(0.2) - S.ramp(0.4) - S.ramp(0.6) + S.ramp(0.8))  -- Table I, case 2
local run = sys:simulate{ command = command, t_end = opts.t_end or 1.0, output_dt = 1e-3 }
hyd.scenario.report(run, "case2", opts, 2)   -- Figure 4
