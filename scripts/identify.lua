-- scripts/identify.lua: parameter identification from a test rig's measurements.
-- A "measured" run is made from the Table I system with three parameters changed
-- (bulk modulus: entrained air; Coulomb friction; valve rated flow), seeded noise is
-- added to x and the two chamber pressures, and the data go to a CSV as a rig would
-- write them. hyd.fit then starts from the nominal preset and fits the three back
-- from that file, and the script prints estimates, true values and 95 % intervals.
--   hydlua scripts/identify.lua [--out DIR] [--no-plot]
-- Writes DIR/identify_data.csv (the measurements), DIR/identify.csv (one row per
-- parameter: true, start, estimate, standard error, interval) and DIR/identify.png
-- (data and fitted run). Exits with an error if a true value lies outside its
-- interval: the scenario test (tests/CMakeLists.txt) relies on that.
--
-- The weights are 1/sigma of each channel's noise, so a psi of pressure noise and
-- a thousandth of an inch of position noise count by their accuracy (hyd.fit takes
-- weights; the intervals come from the residual variance, so only their ratios
-- matter). The noise is Gaussian, drawn by hyd.sweep.uniform01 (SplitMix64 keyed by
-- seed, sample and channel) through Box-Muller: the same seed, the same data.
local hyd = require("hyd")
local S = hyd.signal
local opts = hyd.scenario.args(arg)
local fmt = string.format

local command = 0.3 * (S.step(0.2) - S.step(0.7))   -- case 1: 30 % opening for 0.5 s
local t_end, output_dt = 1.0, 2e-3
local solver = { rtol = 1e-8 }
local truth = { ["fluid.bulk_modulus"] = 70000, ["actuator.coulomb"] = 62, ["valve.rated_flow"] = 36 }
local bounds = { ["fluid.bulk_modulus"] = { 2e4, 3e5 }, ["actuator.coulomb"] = { 5, 74 },
  ["valve.rated_flow"] = { 20, 60 } }
local sigma = { x = 0.002, pcap = 8, prod = 8 }    -- in, psi, psi
local seed = 2

-- the rig: the Table I system with the true values
local rig = hyd.presets.tm101644()
for path, v in pairs(truth) do
  local s, k = path:match("^(.-)%.(.+)$")
  rig[s][k] = v
end
local clean = hyd.system(rig):simulate{ command = command, t_end = t_end, output_dt = output_dt, solver = solver }
assert(clean.status == "ok", clean.message)

-- the measurements, with noise, as a CSV with a time column
local channels = { "x", "pcap", "prod" }
local function gauss(i, j)
  local u1, u2 = hyd.sweep.uniform01(seed, i, j, 0), hyd.sweep.uniform01(seed, i, j, 1)
  return math.sqrt(-2 * math.log(u1)) * math.cos(2 * math.pi * u2)
end
local t = clean:get("t")
local measured = { t = t }
for j, c in ipairs(channels) do
  local v, noisy = clean:get(c), {}
  for i = 1, #t do noisy[i] = v[i] + sigma[c] * gauss(i, j) end
  measured[c] = noisy
end
hyd.core.mkdir_p(opts.out)
local data_csv = opts.out .. "/identify_data.csv"
local lines = { fmt("t [s],x [%s],pcap [%s],prod [%s]", clean:unit("x"), clean:unit("pcap"), clean:unit("prod")) }
for i = 1, #t do
  lines[#lines + 1] = table.concat({ hyd.core.fmt(t[i]), hyd.core.fmt(measured.x[i]),
    hyd.core.fmt(measured.pcap[i]), hyd.core.fmt(measured.prod[i]) }, ",")
end
assert(hyd.core.write_file(data_csv, table.concat(lines, "\n") .. "\n"))

-- the fit, from the nominal preset and the file
local nominal = hyd.presets.tm101644()
local match = {}
for _, c in ipairs(channels) do match[c] = 1 / sigma[c] end
local fit = hyd.fit{ params = nominal, command = command, data = data_csv, match = match,
  estimate = bounds, t_end = t_end, output_dt = output_dt, solver = solver }

local out, inside = {}, true
out[1] = fmt("identify: %d samples of %s from %s (noise sigma x %.3g in, pcap/prod %.3g psi, seed %d)",
  #t, table.concat(channels, ", "), data_csv, sigma.x, sigma.pcap, seed)
out[2] = fmt("  %s, %d iterations, %d runs for residuals, %d Jacobians (%s)", fit.message, fit.iterations,
  fit.evals, fit.jacobian_evals, fit.jacobian == "sensitivity" and "CVODES sensitivities, one run each"
    or fmt("central differences, %d runs each", 2 * #fit.names))
out[3] = fmt("  %-20s %12s %12s %12s %11s   %-27s %s", "parameter", "true", "start", "estimate", "std error",
  "95 % interval", "")
local rows = { "parameter,true,start,estimate,se,lo95,hi95,inside" }
for _, path in ipairs(fit.names) do
  local s, k = path:match("^(.-)%.(.+)$")
  local iv, tv = fit.interval[path], truth[path]
  local ok = tv >= iv[1] and tv <= iv[2]
  inside = inside and ok
  out[#out + 1] = fmt("  %-20s %12.6g %12.6g %12.6g %11.3g   [%11.6g, %11.6g] %s", path, tv, nominal[s][k],
    fit.estimates[path], fit.se[path], iv[1], iv[2], ok and "contains the true value" or "** MISSES the true value")
  rows[#rows + 1] = table.concat({ path, hyd.core.fmt(tv), hyd.core.fmt(nominal[s][k]),
    hyd.core.fmt(fit.estimates[path]), hyd.core.fmt(fit.se[path]), hyd.core.fmt(iv[1]), hyd.core.fmt(iv[2]),
    tostring(ok) }, ",")
end
out[#out + 1] = "  correlation:"
for i, a in ipairs(fit.names) do
  local r = {}
  for j = 1, #fit.names do r[j] = fmt("%+7.3f", fit.correlation[i][j]) end
  out[#out + 1] = fmt("    %-20s %s", a, table.concat(r, " "))
end
local rms = {}
for _, c in ipairs(channels) do rms[#rms + 1] = fmt("%s %.4g (noise %.4g)", c, fit.rms[c], sigma[c]) end
out[#out + 1] = "  residual RMS: " .. table.concat(rms, ", ")
io.write(table.concat(out, "\n"), "\n")

local csv = opts.out .. "/identify.csv"
assert(hyd.core.write_file(csv, table.concat(rows, "\n") .. "\n"))
local wrote = { data_csv, csv }
if opts.plot then
  local png = opts.out .. "/identify.png"
  -- the measurements as a run-like table for hyd.plot
  local data = { columns = function() return { "t", "x", "pcap", "prod" } end,
    get = function(_, name) return measured[name] end,
    unit = function(_, name) return clean:unit(name) end }
  local layout = { title = "identify: measured (noisy) and fitted run",
    panels = { { title = "Piston position (X)", left = { "x" } },
      { title = "Cap pressure (PCAP)", left = { "pcap" } },
      { title = "Rod pressure (PROD)", left = { "prod" } } } }
  local ok, err = hyd.plot.runs(png, layout, { data, fit.run }, { labels = { "measured", "fitted" } })
  if not ok then io.write("  wrote ", table.concat(wrote, ", "), "\n"); error(err, 0) end
  wrote[#wrote + 1] = png
end
io.write("  wrote ", table.concat(wrote, ", "), "\n")
if fit.status ~= "ok" then error("identify: the fit did not converge: " .. fit.message, 0) end
if not inside then error("identify: a true value lies outside its 95 % interval", 0) end
