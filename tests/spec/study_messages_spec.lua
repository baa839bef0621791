-- study_messages_spec.lua: the messages of the studies' argument errors as the
-- user meets them. Those core.sweep raises (the command, load, solver and
-- controller readers sys:simulate shares) name the study, the field and what was
-- expected, at the caller's line, with no location inside lua/hyd (they read
-- "sweep.lua:811: bad command ..." before).
local hyd = require("hyd")

local P = hyd.presets.tm101644()
local TWO = hyd.merge(P, { axes = { { name = "a1" }, { name = "a2" } } })
local VARY = { ["valve.bandwidth_hz"] = { 20 } }

-- The message of f(o), called from this file's line (not through pcall itself:
-- the study raises at its caller's level).
local function message(f, o)
  local ok, err = pcall(function() local r = f(o); return r end)
  assert.is_false(ok, "expected an error")
  return tostring(err)
end

-- It starts with this spec's location, then the study's name; no lua/hyd file.
local function clean(err, study)
  assert.matches("^[^\n]*study_messages_spec%.lua:%d+: " .. study:gsub("%.", "%%.") .. ": ", err)
  assert.is_nil(err:find("sweep.lua:", 1, true), err)
  assert.is_nil(err:find("hyd/study_[%w_]*%.lua:"), err)   -- lua/hyd/study_run.lua, study_options.lua ...
  assert.is_nil(err:find("fit.lua:", 1, true), err)
  assert.is_nil(err:find("stack traceback", 1, true), err)
end

describe("a study's argument errors", function()
  it("read cleanly at the caller's line for a single-axis set", function()
    local base = { params = P, vary = VARY, t_end = 0.05, outputs = { x = "max:x" } }
    local function with(k, v)
      local o = {}
      for key, x in pairs(base) do o[key] = x end
      o.command = 0.1
      o[k] = v
      return o
    end
    local cases = {
      { "command", "zz", "bad command: expected a signal, number or function, got string" },
      { "load_force", {}, "bad load_force: expected a signal, number or function, got table" },
      { "output_dt", -1, "output_dt must be a finite number > 0, got -1" },
      { "solver", { method = "zz" }, "solver: method must be \"bdf\", \"adams\", \"rk4\" or \"erk\", got zz" },
    }
    for _, c in ipairs(cases) do
      local err = message(hyd.sweep, with(c[1], c[2]))
      clean(err, "hyd.sweep")
      assert.truthy(err:find(c[3], 1, true), err)
    end
    local mc = with("command", "zz")
    mc.vary, mc.samples, mc.draw = nil, 2, { ["valve.bandwidth_hz"] = hyd.dist.uniform(10, 20) }
    local err = message(hyd.montecarlo, mc)
    clean(err, "hyd.montecarlo")
    assert.truthy(err:find("hyd.montecarlo: bad command: expected a signal", 1, true), err)
    local ctl = with("controller", 3)
    ctl.command, ctl.reference = nil, 0.5
    err = message(hyd.sweep, ctl)
    clean(err, "hyd.sweep")
    assert.truthy(err:find("hyd.sweep: controller must be a hyd.controller.pid{...} or a table", 1, true), err)
  end)

  it("read cleanly for a set with axes", function()
    local o = { params = TWO, vary = { ["axes.a1.valve.bandwidth_hz"] = { 20 } }, t_end = 0.05,
      outputs = { x = "max:a1.x" } }
    o.command = { b1 = 0.1 }
    local err = message(hyd.sweep, o)
    clean(err, "hyd.sweep")
    assert.truthy(err:find("hyd.sweep: command: unknown axis 'b1'; did you mean a1?", 1, true), err)
    -- an axis the set has not in a varied path, and a per-axis field without its axis:
    -- refused before any run (they failed every row)
    o.command = { a1 = 0.1 }
    o.vary = { ["axes.b1.actuator.bore"] = { 2 } }
    err = message(hyd.sweep, o)
    clean(err, "hyd.sweep")
    assert.truthy(err:find("axes.b1.actuator.bore: unknown axis \"b1\" (the set's axes: a1, a2); did you mean a1?",
      1, true), err)
    o.vary = { ["actuator.coulomb"] = { 40 } }
    err = message(hyd.sweep, o)
    clean(err, "hyd.sweep")
    assert.truthy(err:find("\"actuator.coulomb\": actuator is each axis's: its path is "
      .. "axes.<axis>.actuator.coulomb (axes: a1, a2)", 1, true), err)
    -- hyd.fit's estimate and hyd.optimize's paths alike (they said "no numeric start
    -- value", or failed in the first evaluation)
    local data = hyd.system(TWO):simulate{ command = { a1 = 0.1 }, t_end = 0.05 }
    err = message(hyd.fit, { params = TWO, data = data, match = { ["a1.x"] = 1 }, progress = false,
      estimate = { ["axes.b1.actuator.coulomb"] = { 10, 100 } } })
    clean(err, "hyd.fit")
    assert.truthy(err:find("hyd.fit: estimate: axes.b1.actuator.coulomb: unknown axis \"b1\"", 1, true), err)
    err = message(hyd.fit, { params = TWO, data = data, match = { ["a1.x"] = 1 }, progress = false,
      estimate = { ["actuator.coulomb"] = { 10, 100 } } })
    assert.truthy(err:find("\"actuator.coulomb\": actuator is each axis's", 1, true), err)
    err = message(hyd.optimize, { params = TWO, paths = { "axes.b1.actuator.coulomb" }, command = { a1 = 0.1 },
      t_end = 0.05, x0 = { 50 }, lo = { 10 }, hi = { 100 }, f = function(run) return run:max("a1.x") end })
    assert.truthy(err:find("hyd.optimize: paths: axes.b1.actuator.coulomb: unknown axis \"b1\"", 1, true), err)
    assert.is_nil(err:find("f failed", 1, true), err)
  end)

  it("read cleanly from hyd.fit, whose runs go through core.sweep inside the fit", function()
    local data = hyd.system(P):simulate{ command = 0.1, t_end = 0.05 }
    local o = { params = P, data = data, match = { x = 1 }, estimate = { ["actuator.coulomb"] = { 10, 200 } },
      progress = false }
    o.command = "zz"
    local err = message(hyd.fit, o)
    clean(err, "hyd.fit")
    assert.truthy(err:find("hyd.fit: bad command: expected a signal, number or function, got string", 1, true), err)
    o.command, o.solver = 0.1, { method = "zz" }
    err = message(hyd.fit, o)
    clean(err, "hyd.fit")
    assert.truthy(err:find("hyd.fit: solver: method must be", 1, true), err)
  end)

  it("read cleanly from hyd.optimize's study form, before NLopt's first evaluation", function()
    local o = { params = TWO, paths = { "fluid.bulk_modulus" }, command = 0.1, t_end = 0.05, x0 = { 1e5 },
      lo = { 5e4 }, hi = { 3e5 }, f = function(run) return run:max("a1.x") end }
    local err = message(hyd.optimize, o)
    clean(err, "hyd.optimize")
    assert.truthy(err:find("hyd.optimize: at x0: simulate: command = number: a system of 2 axes takes a table "
      .. "by axis name", 1, true), err)
    assert.is_nil(err:find("f failed", 1, true), err)
    assert.is_nil(err:find("init.lua:", 1, true), err)
  end)
end)
