-- scripts/case1.lua: TM-101644 case 1 (Figure 3): a 30 % step command to the
-- servovalve at 0.2 s, held 0.5 s, then back to neutral.
--   hydlua scripts/case1.lua [--variant listing] [--t-end 3] [--out DIR] [--no-plot]
local hyd = require("hyd")
local S = hyd.signal
local opts = hyd.scenario.args(arg)

local sys = hyd.system(hyd.presets.tm101644{ variant = opts.variant })
local command = 0.3 * (S.step(0.2) - S.step(0.7))          -- Table I, case 1
local run = sys:simulate{ command = command, t_end = opts.t_end or 1.0, output_dt = 1e-3 }
hyd.scenario.report(run, "case1", opts, 1)   -- Figure 3
