-- scripts/three_axes.lua: three actuators of different sizes on the paper's supply
-- (its 5 gal accumulator charged to 3000 psig), each with the paper's servovalve and
-- piping: a small one (1.5 in bore, 800 lb), the paper's (2 in, 2050 lbm) and a
-- large one (2.5 in, 3000 lb), all vertical. First the paper's 30 % step to all three
-- at once, then to one at a time while the others hold their valves at neutral. The
-- axes share the accumulator: its pressure is what every valve meters from, so one
-- axis's draw dips the supply of the others. It prints, for each run, the dip of
-- the supply pressure (what the idle axes' valves then see), the oil drawn and each
-- axis's peak velocity, and writes out/three_axes.csv (the simultaneous run) and
-- out/three_axes.png (its positions, velocities, supply pressure and flows) and
-- out/three_axes_supply.png (the supply pressure of all four runs).
--   hydlua scripts/three_axes.lua [--t-end 1.0] [--out DIR] [--no-plot]
local hyd = require("hyd")
local S = hyd.signal
local opts = hyd.scenario.args(arg)

-- The paper's set as the template of each axis (hyd.merge), its supply shared.
local p = hyd.merge(hyd.presets.tm101644{ variant = opts.variant }, { axes = {
  { name = "small", actuator = { bore = 1.5, rod = 0.75, weight_load = 800 } },
  { name = "paper" },
  { name = "large", actuator = { bore = 2.5, rod = 1.25, weight_load = 3000 } },
} })
local sys = hyd.system(p)
local names = sys:axes()

local step = 0.3 * (S.step(0.2) - S.step(0.7))          -- case 1's step
local t_end = opts.t_end or 1.0
local function run_with(movers)
  local command = {}
  for _, a in ipairs(movers) do command[a] = step end  -- the others: valve at neutral
  return sys:simulate{ command = command, t_end = t_end, output_dt = 1e-3 }
end

local runs, labels = { run_with(names) }, { "all three" }
for _, a in ipairs(names) do
  runs[#runs + 1] = run_with { a }
  labels[#labels + 1] = a .. " alone"
end

local p0 = runs[1]:get("pacc")[1]
io.write(string.format("three_axes: %s on one %g gal accumulator at %g psig (%s)\n",
  table.concat(names, ", "), p.accumulator.volume, p0, opts.variant))
io.write(string.format("  %-12s %10s %10s %10s", "30 % step to", "supply dip", "min pacc", "oil drawn"))
for _, a in ipairs(names) do io.write(string.format(" %9s", a)) end
io.write("\n")
io.write(string.format("  %-12s %10s %10s %10s", "", "[psi]", "[psig]", "[in^3]"))
for _ = 1, #names do io.write(string.format(" %9s", "[in/s]")) end
io.write("\n")
for i, run in ipairs(runs) do
  if run.status ~= "ok" then error("three_axes: " .. labels[i] .. ": " .. tostring(run.message), 0) end
  local pmin = run:min("pacc")
  io.write(string.format("  %-12s %10.1f %10.1f %10.2f", labels[i], p0 - pmin, pmin, run:max("delvol")))
  for _, a in ipairs(names) do io.write(string.format(" %9.3f", run:max(a .. ".xdot"))) end
  io.write("\n")
end
-- The dip one axis causes in the others: while it alone moves, the idle axes'
-- valves meter from a supply that much lower (their ports see pacc: no flow, no loss).
local dips, sum = {}, 0
for i, a in ipairs(names) do
  dips[i] = string.format("%s %.1f psi", a, p0 - runs[i + 1]:min("pacc"))
  sum = sum + (p0 - runs[i + 1]:min("pacc"))
end
io.write("  each alone dips the others' supply by " .. table.concat(dips, ", ")
  .. string.format("; together %.1f psi (the sum alone: %.1f)\n", p0 - runs[1]:min("pacc"), sum))

hyd.core.mkdir_p(opts.out)
local csv = opts.out .. "/three_axes.csv"
assert(runs[1]:write_csv(csv))
local wrote = { csv }
if opts.plot then
  local png = opts.out .. "/three_axes.png"
  assert(hyd.plot.run(runs[1], png, hyd.figures.axes(names, "a 30 % Step Command to All Three Servovalves")))
  local supply = opts.out .. "/three_axes_supply.png"
  assert(hyd.plot.runs(supply, { title = "Supply Pressure: 30 % Step to All Three, and to Each Alone",
    panels = { { title = "Accumulator Pressure (PACC) Versus Time", left = { "pacc" } },
               { title = "Total Supply Flow (QSUPG) Versus Time", left = { "qsupg" } } } },
    runs, { labels = labels }))
  wrote[#wrote + 1], wrote[#wrote + 2] = png, supply
end
io.write("  wrote " .. table.concat(wrote, ", ") .. "\n")
