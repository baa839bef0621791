-- optimize_spec.lua: hyd.optimize over NLopt: each method finds known minima, COBYLA
-- honours an inequality constraint, max_evals is a hard limit, an error in f stops
-- NLopt and is raised afterwards (and the next optimisation is unharmed), the study
-- form runs the scenario with x put into controller and parameter paths, and bad
-- input is refused by name.
local hyd = require("hyd")
local helpers = require("helpers")
local S = hyd.signal

local function quad(x) return (x[1] - 1) ^ 2 + 10 * (x[2] + 0.5) ^ 2 end

describe("hyd.optimize", function()
  for _, method in ipairs(hyd.core.optimize_methods) do
    it(method .. " finds the minimum of a quadratic inside the bounds", function()
      local res = hyd.optimize{ f = quad, x0 = { 0, 0 }, lo = { -2, -2 }, hi = { 2, 2 },
        method = method, xtol = 1e-9, max_evals = 2000 }
      assert.are.equal("ok", res.status)
      assert.is.near(1, res.x[1], 1e-6)
      assert.is.near(-0.5, res.x[2], 1e-6)
      assert.is.near(0, res.f, 1e-10)
      assert.is_true(res.evals > 2 and res.evals <= 2000)
    end)
  end

  it("stops at a bound when the minimum lies beyond it", function()
    local res = hyd.optimize{ f = quad, x0 = { 0, 0 }, lo = { -2, 0 }, hi = { 2, 2 },
      method = "bobyqa", xtol = 1e-10 }
    assert.is.near(0, res.x[2], 1e-8)
    assert.is.near(1, res.x[1], 1e-6)
  end)

  it("cobyla: min x + y on the unit disc is at -(1, 1)/sqrt 2", function()
    local res = hyd.optimize{ f = function(x) return x[1] + x[2] end, x0 = { 0.5, 0.5 },
      lo = { -2, -2 }, hi = { 2, 2 }, method = "cobyla", xtol = 1e-10,
      constraints = { function(x) return x[1] ^ 2 + x[2] ^ 2 - 1 end } }
    assert.is.near(-1 / math.sqrt(2), res.x[1], 1e-6)
    assert.is.near(-1 / math.sqrt(2), res.x[2], 1e-6)
    assert.is.near(-math.sqrt(2), res.f, 1e-7)
  end)

  it("max_evals bounds the evaluations", function()
    local n = 0
    local res = hyd.optimize{ f = function(x) n = n + 1; return quad(x) end, x0 = { 0, 0 },
      lo = { -2, -2 }, hi = { 2, 2 }, max_evals = 7, xtol = 1e-14 }
    assert.are.equal("max_evals", res.status)
    assert.are.equal(7, res.evals)
    assert.are.equal(7, n)
  end)

  it("an error in f stops NLopt and is raised after it returned; f is not called again", function()
    local calls = 0
    local ok, err = pcall(hyd.optimize, { f = function(x)
      calls = calls + 1
      if calls == 5 then error("boom at " .. x[1]) end
      return quad(x)
    end, x0 = { 0, 0 }, lo = { -2, -2 }, hi = { 2, 2 } })
    assert.is_false(ok)
    assert.matches("hyd.optimize: f failed %(evaluation 5%): .*boom at", err)
    assert.are.equal(5, calls)
    -- a constraint's error names it; a non-number result is refused
    helpers.raises("constraints[1] failed", hyd.optimize, { f = quad, x0 = { 0, 0 }, lo = { -2, -2 },
      hi = { 2, 2 }, method = "cobyla", constraints = { function() error({}) end } })
    helpers.raises("returned nil, expected a number", hyd.optimize,
      { f = function() end, x0 = { 0 }, lo = { -1 }, hi = { 1 } })
    -- the next optimisation runs as if nothing happened
    local res = hyd.optimize{ f = quad, x0 = { 0, 0 }, lo = { -2, -2 }, hi = { 2, 2 }, xtol = 1e-9 }
    assert.is.near(1, res.x[1], 1e-6)
  end)

  it("refuses bad input by name", function()
    local function base() return { f = quad, x0 = { 0, 0 }, lo = { -2, -2 }, hi = { 2, 2 } } end
    local o = base(); o.lo[2] = 3
    helpers.raises("lo[2] = 3 >= hi[2] = 2: expected lo < hi", hyd.optimize, o)
    o = base(); o.hi[1] = -2
    helpers.raises("lo[1] = -2 >= hi[1] = -2", hyd.optimize, o)
    o = base(); o.x0[1] = 5
    helpers.raises("x0[1] = 5 is outside [lo, hi]", hyd.optimize, o)
    o = base(); o.lo = { -1 }
    helpers.raises("lo has 1 entries, x0 has 2", hyd.optimize, o)
    o = base(); o.method = "simplex"
    helpers.raises("method = simplex: expected \"neldermead\", \"bobyqa\" or \"cobyla\"", hyd.optimize, o)
    o = base(); o.constraints = { function() return 0 end }
    helpers.raises("constraints need method = \"cobyla\"", hyd.optimize, o)
    o = base(); o.maxevals = 3
    helpers.raises("unknown option 'maxevals'; did you mean max_evals?", hyd.optimize, o)
    o = base(); o.f = nil
    helpers.raises("f must be a function", hyd.optimize, o)
    o = base(); o.x0[2] = 0 / 0
    helpers.raises("x0[2] = ", hyd.optimize, o)
    o = base(); o.t_end = 1
    helpers.raises("t_end belongs to the study form", hyd.optimize, o)
  end)
end)

describe("hyd.optimize over a scenario (paths)", function()
  local ref = 0.5 + 2 * S.step(0.05)
  local pid = hyd.controller.pid{ kp = 0.45, ki = 0.6, kd = 0.001, rate_hz = 500 }

  it("puts x into the controller and parameter paths; its run is the one simulate gives", function()
    local seen = {}
    local res = hyd.optimize{ paths = { "controller.kp", "valve.bandwidth_hz" }, controller = pid,
      reference = ref, t_end = 0.3, output_dt = 1e-3, x0 = { 0.45, 25 }, lo = { 0.2, 10 }, hi = { 0.8, 60 },
      max_evals = 6, f = function(run, x)
        seen[#seen + 1] = x[1]
        return (run:at(0.2, "x") - 2.3) ^ 2
      end }
    assert.are.equal(6, res.evals)
    assert.are.equal(res.x[1], res.controller.kp)
    assert.are.equal(0.6, res.controller.ki)      -- the rest of the PID is the study's
    assert.are.equal(res.x[2], res.params.valve.bandwidth_hz)
    local p = hyd.presets.tm101644()
    p.valve.tau, p.valve.bandwidth_hz = nil, res.x[2]
    local direct = hyd.system(p):simulate{ reference = ref, controller = hyd.controller.pid{ kp = res.x[1],
      ki = 0.6, kd = 0.001, rate_hz = 500 }, t_end = 0.3, output_dt = 1e-3 }
    assert.are.equal(direct:at(0.2, "x"), res.run:at(0.2, "x"))
    assert.is.near(res.f, (direct:at(0.2, "x") - 2.3) ^ 2, 0)
  end)

  it("refuses unknown paths and controller paths without a PID by name", function()
    local o = { paths = { "controller.kq" }, controller = pid, reference = ref, x0 = { 1 }, lo = { 0 },
      hi = { 2 }, f = function() return 0 end }
    helpers.raises("unknown controller path \"controller.kq\"", hyd.optimize, o)
    o.paths = { "valve.bandwith_hz" }
    helpers.raises("unknown parameter \"valve.bandwith_hz\"", hyd.optimize, o)
    helpers.raises("\"controller.kp\" needs controller = hyd.controller.pid",
      hyd.optimize, { paths = { "controller.kp" }, command = 0.1, x0 = { 1 }, lo = { 0 }, hi = { 2 },
        f = function() return 0 end })
  end)
end)
