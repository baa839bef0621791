-- axes_gains_spec.lua: studies of a set with axes that vary one axis's PID gains
-- ("axes.a1.controller.kp"), as single-axis studies vary "controller.kp": every
-- row of hyd.sweep and hyd.montecarlo equals sys:simulate with that row's PID on
-- that axis, bit for bit; hyd.fit and hyd.optimize recover a gain; the paths that
-- cannot be varied are refused by name, before any run.
local hyd = require("hyd")
local helpers = require("helpers")
local S = hyd.signal

local P = hyd.presets.tm101644()
local CASE1 = 0.3 * (S.step(0.2) - S.step(0.7))
local REF = 0.5 + 6 * S.step(0.1)
-- two axes of different bores: a1 closed loop, a2 open loop on one supply
local SET = hyd.merge(P, { axes = { { name = "a1" }, { name = "a2", actuator = { bore = 2.5 } } } })

local function pid(kp, kd) return hyd.controller.pid{ kp = kp, ki = 0.5, kd = kd or 0 } end

local function by_hand(p, kp, kd, t_end)
  return hyd.system(p):simulate{ controller = { a1 = pid(kp, kd) }, reference = { a1 = REF },
    command = { a2 = CASE1 }, t_end = t_end, output_dt = 1e-3 }
end

describe("a study of a set with axes varying one axis's gains", function()
  it("runs each row as sys:simulate runs that row's PID on that axis, bit for bit", function()
    local st = hyd.sweep{ params = SET, vary = { { "axes.a1.controller.kp", { 1, 3 } },
      { "axes.a2.actuator.coulomb", { 40, 60 } } }, controller = { a1 = pid(2) }, reference = { a1 = REF },
      command = { a2 = CASE1 }, t_end = 0.6, output_dt = 1e-3, workers = 2,
      outputs = { x1 = "max:a1.x", u1 = "max:a1.u", x2 = "at:0.6:a2.x", p = "min:pacc" } }
    assert.is_nil(st.note)   -- the PIDs ran on the workers
    assert.equal("1/in", st:unit("axes.a1.controller.kp"))
    for _, r in ipairs(st.rows) do
      assert.equal("ok", r.status, r.message)
      local run = by_hand(hyd.merge(SET, { ["axes.a2.actuator.coulomb"] = r["axes.a2.actuator.coulomb"] }),
        r["axes.a1.controller.kp"], 0, 0.6)
      assert.equal(run:max("a1.x"), r.x1)
      assert.equal(run:max("a1.u"), r.u1)
      assert.equal(run:at(0.6, "a2.x"), r.x2)
      assert.equal(run:min("pacc"), r.p)
    end
    -- the gain acts: the loops of kp 1 and kp 3 differ
    assert.is_true(math.abs(st.rows[1].x1 - st.rows[3].x1) > 0.1)
    -- a gain the constructor refuses fails its row only
    local bad = hyd.sweep{ params = SET, vary = { ["axes.a1.controller.kp"] = { 1, -1 } },
      controller = { a1 = pid(2) }, reference = { a1 = REF }, t_end = 0.1, outputs = { x = "max:a1.x" } }
    assert.equal("ok", bad.rows[1].status)
    assert.equal("failed", bad.rows[2].status)
    assert.truthy(bad.rows[2].message:find("kp = -1", 1, true), bad.rows[2].message)
  end)

  it("keeps the other axis's Lua controller as it is, on the calling thread", function()
    local luactl = { rate_hz = 500, update = function(_, m) return 0.5 * (m.ref - m.x) end }
    local st = hyd.sweep{ params = SET, vary = { ["axes.a1.controller.kp"] = { 1, 3 } },
      controller = { a1 = pid(2), a2 = luactl }, reference = { a1 = REF, a2 = REF }, t_end = 0.3,
      output_dt = 1e-3, outputs = { x1 = "max:a1.x", x2 = "max:a2.x" } }
    assert.truthy(st.note:find("calling thread", 1, true))
    for _, r in ipairs(st.rows) do
      assert.equal("ok", r.status, r.message)
      local run = hyd.system(SET):simulate{ controller = { a1 = pid(r["axes.a1.controller.kp"]), a2 = luactl },
        reference = { a1 = REF, a2 = REF }, t_end = 0.3, output_dt = 1e-3 }
      assert.equal(run:max("a1.x"), r.x1)
      assert.equal(run:max("a2.x"), r.x2)
    end
  end)

  it("draws them in hyd.montecarlo, each sample its own PID", function()
    local mc = hyd.montecarlo{ params = SET, samples = 3, draw = { ["axes.a1.controller.kd"] = hyd.dist.uniform(0, 0.01) },
      controller = { a1 = pid(0.6) }, reference = { a1 = REF }, command = { a2 = CASE1 }, t_end = 0.3,
      output_dt = 1e-3, outputs = { u = "max:a1.u" } }
    for _, r in ipairs(mc.rows) do
      assert.equal("ok", r.status, r.message)
      assert.equal(by_hand(SET, 0.6, r["axes.a1.controller.kd"], 0.3):max("a1.u"), r.u)
    end
  end)

  it("recovers a gain with hyd.fit and hyd.optimize", function()
    local data = by_hand(SET, 0.35, 0, 0.5)
    local f = hyd.fit{ params = SET, data = data, controller = { a1 = pid(0.6) }, reference = { a1 = REF },
      command = { a2 = CASE1 }, progress = false, match = { ["a1.x"] = 100 },
      estimate = { ["axes.a1.controller.kp"] = { 0.1, 1.0 } } }
    assert.equal("ok", f.status)
    assert.is.near(0.35, f.estimates["axes.a1.controller.kp"], 1e-6 * 0.35)
    assert.equal(f.estimates["axes.a1.controller.kp"], f.controller.a1.kp)
    assert.is_nil(f.controller.a2)   -- the open-loop axis stays so
    local target = data:at(0.3, "a1.x")
    local res = hyd.optimize{ params = SET, paths = { "axes.a1.controller.kp" }, controller = { a1 = pid(0.6) },
      reference = { a1 = REF }, command = { a2 = CASE1 }, t_end = 0.3, output_dt = 1e-3,
      x0 = { 0.6 }, lo = { 0.1 }, hi = { 1.0 }, max_evals = 60,
      f = function(run) return (run:at(0.3, "a1.x") - target) ^ 2 end }
    assert.is.near(0.35, res.x[1], 0.02)
    assert.equal(res.x[1], res.controller.a1.kp)
  end)

  it("refuses, by name and before any run, the gains it cannot vary", function()
    local function refused(frag, vary, o)
      o = o or { controller = { a1 = pid(2) }, reference = { a1 = REF } }
      o.params, o.vary, o.t_end, o.outputs = o.params or SET, vary, 0.1, { x = "max:a1.x" }
      helpers.raises(frag, hyd.sweep, o)
    end
    refused("hyd.sweep: \"controller.kp\": a set with axes has a controller per axis: its gains are "
      .. "axes.<axis>.controller.kp (axes: a1, a2)", { ["controller.kp"] = { 1 } })
    refused("hyd.sweep: \"axes.a2.controller.kp\" needs controller.a2 = hyd.controller.pid{...} (got no controller)",
      { ["axes.a2.controller.kp"] = { 1 } })
    refused("(got a Lua controller)", { ["axes.a1.controller.kp"] = { 1 } },
      { controller = { a1 = { update = function() return 0 end } }, reference = { a1 = REF } })
    refused("hyd.sweep: \"axes.b1.controller.kp\": unknown axis \"b1\" (the set's axes: a1, a2); did you mean a1?",
      { ["axes.b1.controller.kp"] = { 1 } })
    refused("unknown controller path \"axes.a1.controller.kpp\" (expected axes.a1.controller.<key>",
      { ["axes.a1.controller.kpp"] = { 1 } })
    refused("hyd.sweep: \"axes.a1.controller.kp\" names an axis, but params has no axes (its gains are controller.kp)",
      { ["axes.a1.controller.kp"] = { 1 } }, { params = P, controller = pid(2), reference = REF })
    -- hyd.fit names the same reason (it said "got a Lua controller" of the table by axis name)
    local err = helpers.raises("hyd.fit: \"controller.kp\": a set with axes has a controller per axis",
      hyd.fit, { params = SET, data = by_hand(SET, 0.35, 0, 0.05), controller = { a1 = pid(0.6) },
        reference = { a1 = REF }, match = { ["a1.x"] = 1 }, estimate = { ["controller.kp"] = { 0.1, 1 } } })
    assert.is_nil(err:find("Lua controller", 1, true))
  end)
end)
