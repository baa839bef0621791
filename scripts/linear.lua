-- scripts/linear.lua: linear analysis of TM-101644's actuator, as ACSL's ANALYZE
-- gave the paper its poles. For x = 1, 4, 8.5, 12 and 16 in it prints every pole
-- with its natural frequency and damping, under section 2.5's assumptions (with
-- eq. (25)'s W_N and eq. (26)'s xi beside the eigenvalue figures) and for the full
-- model; then it writes the Bode data of X/Ycmd (and xdot, pcap, prod) at x = 8.5 in.
--   hydlua scripts/linear.lua [--variant listing] [--out DIR]
local hyd = require("hyd")
local opts = hyd.scenario.args(arg)

local sys = hyd.system(hyd.presets.tm101644{ variant = opts.variant })

-- Numerical zeros (the integrator x, the chamber pressure level, the accumulator
-- volume) come out of the eigenvalue routine as +-1e-17: print them as 0.
local function clean(v) return math.abs(v) < 1e-9 and 0 or v end

local function pole_table(lin, paper)
  print("     real [1/s]   imag [rad/s]    wn [rad/s]   wn [Hz]     zeta"
    .. (paper and "   | eq.(25) W_N [rad/s]  [Hz]   eq.(26) xi" or ""))
  for _, p in ipairs(lin.poles) do
    local re, im = clean(p.re), clean(p.im)
    local wn = math.sqrt(re ^ 2 + im ^ 2)
    local line = string.format("  %13.5f  %13.5f", re, im)
    if wn > 0 then
      line = line .. string.format("  %12.4f  %8.4f  %9.5f", wn, wn / (2 * math.pi), -re / wn)
    end
    if paper and im > 0 then
      line = line .. string.format("   | %15.4f  %8.4f  %10.5f", paper.wn, paper.hz, paper.zeta)
    end
    print(line)
  end
end

print(string.format("tm101644 (%s): poles about rest at ycmd = 0", opts.variant))
for _, x in ipairs{ 1, 4, 8.5, 12, 16 } do
  local lin = sys:linearize{ x = x, paper_assumptions = true }
  print(string.format("\nx = %g in, paper assumptions (states %s)", x, table.concat(lin.states, " ")))
  pole_table(lin, lin.paper)
  print(string.format("  velocity gain xdot/ycmd: %.4f in/s (eq. 24: %.4f, with Kv sqrt(Psp/2) = %.4f in^3/s)",
    lin.velocity_gain, lin.paper.velocity_gain, lin.paper.flow_gain))
  lin = sys:linearize{ x = x }
  print(string.format("x = %g in, full model (states %s)", x, table.concat(lin.states, " ")))
  pole_table(lin)
end

-- Bode data at mid-stroke under the paper's assumptions (zero overlap: with the
-- preset's deadband the closed valve passes no small signal at all).
local lin = sys:linearize{ x = 8.5, paper_assumptions = true }
-- 0.1-100 Hz, 40 per decade, and dense around each mode (lin:bode_freqs).
local freqs = lin:bode_freqs()
local bode = lin:bode(freqs)
require("hyd.core").mkdir_p(opts.out)
local path = opts.out .. "/bode.csv"
assert(hyd.linear.write_bode_csv(bode, path))
print(string.format("\nwrote %s (X/Ycmd, xdot, pcap, prod per unit ycmd at x = 8.5 in, 0.1-100 Hz, %d frequencies)", path, #freqs))
local png, err = lin:plot_bode(opts.out .. "/bode.png", { freqs = freqs })
if not png then error(err, 0) end
print("wrote " .. png)
