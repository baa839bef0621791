-- fit_spec.lua: hyd.fit (Levenberg-Marquardt by cminpack; the Jacobian from CVODES's
-- sensitivities or central differences on the sweep's thread pool, which agree):
-- noise-free data are fitted back to 1e-6
-- relative, from a run (with its own inputs) and from its CSV alike; only the
-- weights' ratios matter; a controller gain is estimated like a parameter; the
-- statistics are those of the Jacobian at the estimate; bad input is refused by
-- name; a failing run stops the fit with its message.
local hyd = require("hyd")
local helpers = require("helpers")
local S = hyd.signal

local cmd = 0.3 * (S.step(0.1) - S.step(0.4))
local solver = { rtol = 1e-9 }
local truth = { ["fluid.bulk_modulus"] = 140000, ["actuator.coulomb"] = 62, ["valve.rated_flow"] = 36 }
local bounds = { ["fluid.bulk_modulus"] = { 5e4, 3e5 }, ["actuator.coulomb"] = { 10, 74 },
  ["valve.rated_flow"] = { 20, 60 } }
local match = { x = 100, pcap = 0.01, prod = 0.01 }

local function with(values)
  local p = hyd.presets.tm101644()
  for path, v in pairs(values) do
    local s, k = path:match("^(.-)%.(.+)$")
    p[s][k] = v
  end
  return p
end

local data = hyd.system(with(truth)):simulate{ command = cmd, t_end = 0.6, output_dt = 2e-3, solver = solver }

describe("hyd.fit", function()
  local fit
  it("recovers the parameters of noise-free data to 1e-6 relative (inputs taken from the data's run)", function()
    fit = hyd.fit{ params = hyd.presets.tm101644(), data = data, match = match, estimate = bounds,
      progress = false }
    assert.are.equal("ok", fit.status)
    assert.are.same({ "actuator.coulomb", "fluid.bulk_modulus", "valve.rated_flow" }, fit.names)
    for path, v in pairs(truth) do
      assert.is.near(v, fit.estimates[path], 1e-6 * v)
      assert.is_true(fit.se[path] >= 0)
    end
    assert.is_true(fit.iterations >= 2)
    assert.are.equal(3 * #data, fit.m)
    assert.are.equal(fit.m - 3, fit.dof)     -- full rank
    for _, c in ipairs { "x", "pcap", "prod" } do assert.is_true(fit.rms[c] < 1e-6 * data:max(c)) end
    -- the fitted run is the run of the fitted set
    assert.are.equal(fit.params.fluid.bulk_modulus, fit.estimates["fluid.bulk_modulus"])
    local again = hyd.system(fit.params):simulate{ command = cmd, t_end = 0.6, output_dt = 2e-3, solver = solver }
    assert.are.same(again:get("x"), fit.run:get("x"))
  end)

  it("reports intervals and a correlation matrix from the Jacobian at the estimate", function()
    for i = 1, 3 do
      assert.is.near(1, fit.correlation[i][i], 1e-12)
      for j = 1, 3 do
        assert.is.near(fit.correlation[i][j], fit.correlation[j][i], 1e-12)
        assert.is_true(math.abs(fit.correlation[i][j]) <= 1 + 1e-12)
        assert.is.near(fit.cov[i][j] / math.sqrt(fit.cov[i][i] * fit.cov[j][j]), fit.correlation[i][j], 1e-12)
      end
      local path = fit.names[i]
      local iv = fit.interval[path]
      assert.is.near(fit.estimates[path] - fit.t_quantile * fit.se[path], iv[1], 1e-9 * math.abs(iv[1]))
      assert.is.near(fit.estimates[path] + fit.t_quantile * fit.se[path], iv[2], 1e-9 * math.abs(iv[2]))
    end
    -- Student's t(0.975) with 900 degrees of freedom: 1.962603329537191 (the
    -- regularised incomplete beta inverted to 30 digits); 3, 10, 50 likewise
    assert.are.equal(900, fit.dof)
    assert.is.near(1.962603329537191, fit.t_quantile, 1e-12)
    local t975 = require("hyd.fit").t975
    assert.is.near(3.1824463052837096, t975(3), 1e-15)
    assert.is.near(2.2281388519862747, t975(10), 1e-5)
    assert.is.near(2.0085591121007611, t975(50), 1e-8)
  end)

  it("fits a CSV with a time column as it fits the run, and only the weights' ratios matter", function()
    -- the run with a little deterministic "noise", written as a rig would
    local dir = helpers.tmpdir()
    local csv = dir .. "/rig.csv"
    local t, x, pcap = data:get("t"), data:get("x"), data:get("pcap")
    local rng = helpers.rng(7)
    local lines = { "t [s],x [in],pcap [psig]" }
    for i = 1, #t do
      lines[i + 1] = string.format("%.17g,%.17g,%.17g", t[i], x[i] + 0.002 * (rng() - 0.5),
        pcap[i] + 10 * (rng() - 0.5))
    end
    helpers.write(csv, table.concat(lines, "\n") .. "\n")
    local o = { params = with { ["fluid.bulk_modulus"] = 100000 }, command = cmd, data = csv, solver = solver,
      match = { x = 100, pcap = 0.01 }, estimate = { ["fluid.bulk_modulus"] = { 5e4, 3e5 } }, progress = false }
    local p = o.params
    p.actuator.coulomb, p.valve.rated_flow = truth["actuator.coulomb"], truth["valve.rated_flow"]
    local a = hyd.fit(o)
    assert.is.near(140000, a.estimates["fluid.bulk_modulus"], 4 * a.se["fluid.bulk_modulus"])
    assert.is_true(a.se["fluid.bulk_modulus"] > 0)
    -- the residual RMS is the noise's: uniform on +-0.001 in and +-5 psi
    assert.is.near(0.002 / math.sqrt(12), a.rms.x, 0.1 * 0.002 / math.sqrt(12))
    assert.is.near(10 / math.sqrt(12), a.rms.pcap, 0.1 * 10 / math.sqrt(12))
    o.match = { x = 1000, pcap = 0.1 }
    local b = hyd.fit(o)
    assert.is.near(a.estimates["fluid.bulk_modulus"], b.estimates["fluid.bulk_modulus"], 1e-7 * 140000)
    assert.is.near(a.se["fluid.bulk_modulus"], b.se["fluid.bulk_modulus"], 1e-4 * a.se["fluid.bulk_modulus"])
  end)

  it("estimates a controller gain (controller.kp) from a closed-loop run", function()
    local ref = 0.5 + 2 * S.step(0.02)
    local pid = hyd.controller.pid{ kp = 0.35, ki = 0.5, kd = 0.001, rate_hz = 500 }
    local run = hyd.system(hyd.presets.tm101644()):simulate{ reference = ref, controller = pid, t_end = 0.3,
      output_dt = 2e-3, solver = solver }
    local f = hyd.fit{ data = run, reference = ref, solver = solver, progress = false,
      controller = hyd.controller.pid{ kp = 0.5, ki = 0.5, kd = 0.001, rate_hz = 500 },
      match = { x = 1 }, estimate = { ["controller.kp"] = { 0.1, 1.0 } } }
    assert.is.near(0.35, f.estimates["controller.kp"], 1e-6 * 0.35)
    assert.are.equal("sensitivity", f.jacobian)   -- the PID's: closed-loop sensitivities
    assert.is_nil(f.jacobian_note)
    assert.are.equal(f.estimates["controller.kp"], f.controller.kp)
  end)

  it("uses CVODES's sensitivity Jacobian where it applies: it agrees with central differences", function()
    local o = { params = hyd.presets.tm101644(), data = data, match = match, estimate = bounds, progress = false }
    o.jacobian = "fd"
    local fd = hyd.fit(o)
    o.jacobian = nil                       -- the default: sensitivities in open loop
    local sens = hyd.fit(o)
    assert.are.equal("fd", fd.jacobian)
    assert.are.equal("sensitivity", sens.jacobian)
    assert.is_nil(sens.jacobian_note)
    for path, v in pairs(truth) do
      assert.is.near(v, sens.estimates[path], 1e-6 * v)
      assert.is.near(fd.se[path], sens.se[path], 0.1 * fd.se[path])
    end
    -- the two Jacobians at the estimate, column by column (measured: 1.1e-5, 4.7e-7, 1.0e-5)
    for j = 1, #fd.names do
      local a, b, num, den = fd.jacobian_matrix[j], sens.jacobian_matrix[j], 0, 0
      for i = 1, #a do
        num = num + (a[i] - b[i]) ^ 2
        den = den + a[i] ^ 2
      end
      assert.is_true(math.sqrt(num / den) < 1e-4, fd.names[j] .. ": " .. math.sqrt(num / den))
    end
  end)

  it("fits an SI set in SI: bounds, data and weights in SI units", function()
    local si = hyd.presets.tm101644{ units = "si" }
    local b0 = si.fluid.bulk_modulus
    local rig = hyd.presets.tm101644{ units = "si" }
    rig.fluid.bulk_modulus = 1.4 * b0
    local run = hyd.system(rig):simulate{ command = cmd, t_end = 0.4, output_dt = 2e-3, solver = solver }
    local f = hyd.fit{ params = si, data = run, match = { x = 1 / 5e-5, pcap = 1 / 5e4 }, progress = false,
      estimate = { ["fluid.bulk_modulus"] = { 0.5 * b0, 3 * b0 } } }
    assert.is.near(1.4 * b0, f.estimates["fluid.bulk_modulus"], 1e-6 * 1.4 * b0)
    assert.are.equal("m", f.run:unit("x"))
  end)

  it("prints a progress line per iteration when asked (a terminal by default)", function()
    local r = helpers.hydlua({ "-e", [[
      local hyd = require("hyd")
      local S = hyd.signal
      local cmd = 0.3 * (S.step(0.1) - S.step(0.4))
      local p = hyd.presets.tm101644()
      p.fluid.bulk_modulus = 1.2e5
      local data = hyd.system(p):simulate{ command = cmd, t_end = 0.5, output_dt = 5e-3 }
      local f = hyd.fit{ data = data, match = { x = 1 }, estimate = { ["fluid.bulk_modulus"] = { 5e4, 3e5 } },
        progress = true, max_evals = 4 }
      print(f.iterations)
      hyd.fit{ data = data, match = { x = 1 }, estimate = { ["fluid.bulk_modulus"] = { 5e4, 3e5 } }, max_evals = 2 }
    ]] })
    assert.are.equal(0, r.code, r.stderr)
    local n = 0
    for line in r.stderr:gmatch("[^\n]+") do
      n = n + 1
      assert.matches("^hyd%.fit: iteration " .. n .. ", rms [%d.e+-]+, fluid%.bulk_modulus = [%d.e+-]+$", line)
    end
    assert.are.equal(tonumber(r.stdout), n)   -- and none from the second fit: stderr is no terminal
  end)

  it("refuses bad input by name", function()
    local function o(over)
      local t = { params = hyd.presets.tm101644(), command = cmd, data = data, match = { x = 1 },
        estimate = { ["fluid.bulk_modulus"] = { 5e4, 3e5 } } }
      for k, v in pairs(over) do t[k] = v end
      return t
    end
    helpers.raises("hyd.fit: estimate: unknown parameter \"fluid.bulk_modulos\" (expected section.key from "
      .. "hyd.params.schema; did you mean fluid.bulk_modulus?)", hyd.fit,
      o { estimate = { ["fluid.bulk_modulos"] = { 1, 2 } } })
    helpers.raises("unknown controller path \"controller.kx\"", hyd.fit,
      o { estimate = { ["controller.kx"] = { 1, 2 } } })
    helpers.raises("estimate[\"fluid.bulk_modulus\"] = { 300000, 50000 }: lo >= hi (expected lo < hi)", hyd.fit,
      o { estimate = { ["fluid.bulk_modulus"] = { 3e5, 5e4 } } })
    helpers.raises("{ 50000, 50000 }: lo >= hi", hyd.fit, o { estimate = { ["fluid.bulk_modulus"] = { 5e4, 5e4 } } })
    helpers.raises("fluid.bulk_modulus = 100000 (the start, from params) is not inside estimate's (120000, 300000)",
      hyd.fit, o { estimate = { ["fluid.bulk_modulus"] = { 1.2e5, 3e5 } } })
    local dir = helpers.tmpdir()
    local csv = dir .. "/only_x.csv"
    assert(data:write_csv(csv, { "t", "x" }))
    helpers.raises("hyd.fit: data " .. csv .. " has no column \"pcap\" (it has t, x)", hyd.fit,
      o { data = csv, match = { x = 1, pcap = 0.01 } })
    local no_t = dir .. "/no_t.csv"
    helpers.write(no_t, "time,x\n0,0.5\n0.1,0.5\n")
    helpers.raises("has no time column t (it has time, x)", hyd.fit, o { data = no_t })
    helpers.raises("hyd.fit: data: " .. dir .. "/missing.csv: No such file", hyd.fit, o { data = dir .. "/missing.csv" })
    helpers.raises("match: unknown column \"xx\"", hyd.fit, o { match = { xx = 1 } })
    helpers.raises("match.x = 0: expected a weight > 0", hyd.fit, o { match = { x = 0 } })
    helpers.raises("t_window must be { t0, t1 } with t0 < t1", hyd.fit, o { t_window = { 0.5, 0.1 } })
    helpers.raises("no data sample inside t_window", hyd.fit, o { t_window = { 5, 6 } })
    helpers.raises("unknown option 'estimates'; did you mean estimate?", hyd.fit, o { estimates = {} })
    helpers.raises("hyd.fit: data must be a run or the path of a CSV file", hyd.fit, o { data = 42 })
    local no_cmd = o { data = "x.csv" }
    no_cmd.command = nil
    helpers.raises("command is required", hyd.fit, no_cmd)
    helpers.raises("jacobian = \"exact\": expected \"sensitivity\" (CVODES) or \"fd\"", hyd.fit,
      o { jacobian = "exact" })
    helpers.raises("jacobian = \"sensitivity\": sensitivities need solver.method bdf or adams, not rk4", hyd.fit,
      o { jacobian = "sensitivity", solver = { method = "rk4", dt = 1e-4 } })
  end)

  it("stops with the failing run's message", function()
    local n = 0
    local err = helpers.raises("hyd.fit: the run at fluid.bulk_modulus = ", hyd.fit, {
      command = function(t) n = n + 1; if n > 3000 then error("rig offline") end; return t > 0.1 and 0.3 or 0 end,
      data = data, match = { x = 1 }, estimate = { ["fluid.bulk_modulus"] = { 5e4, 3e5 } },
      t_end = 0.6, progress = false })
    assert.truthy(err:find("rig offline", 1, true))
  end)
end)
