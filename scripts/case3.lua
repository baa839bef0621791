-- scripts/case3.lua: TM-101644 case 3 (Figure 5): a shallow ramp command, 60 %/s
-- for 0.5 s, held at 30 % for 0.1 s, back to neutral at -60 %/s.
--   hydlua scripts/case3.lua [--variant listing] [--t-end 3] [--out DIR] [--no-plot]
local hyd = require("hyd")
local S = hyd.signal
local opts = hyd.scenario.args(arg)

local sys = hyd.system(hyd.presets.tm101644{ variant = opts.variant })
local command = 0.6 * (S.ramp(0.1) - S.ramp(0.6) - S.ramp(0.7) + S.ramp(1.2))  -- Table I, case 3
local run = sys:simulate{ command = command, t_end = opts.t_end or 1.5, output_dt = 1e-3 }
hyd.scenario.report(run, "case3", opts, 3)   -- Figure 5
