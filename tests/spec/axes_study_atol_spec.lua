-- axes_study_atol_spec.lua: a study of a set with axes takes solver.atol's
-- per-entry keys ("a1.x" = 1e-3) as sys:simulate does, each row's tolerances put
-- in its own system's vector: every row equals sys:simulate with the same solver
-- table, bit for bit (the study refused the key as an unknown option before); a
-- name no row's system has is refused by name before any run.
local hyd = require("hyd")
local helpers = require("helpers")
local S = hyd.signal

local P = hyd.presets.tm101644()
local TWO = hyd.merge(P, { axes = { { name = "a1" }, { name = "a2" } } })
local CMD = { a1 = 0.3 * (S.step(0.2) - S.step(0.7)), a2 = -0.2 * (S.step(0.3) - S.step(0.6)) }

describe("a study of a set with axes", function()
  it("takes solver.atol per entry, each row as sys:simulate runs it", function()
    local one = { atol = { ["a1.x"] = 1e-9, x = 1e-6 } }
    local st = hyd.sweep{ params = TWO, vary = { ["axes.a1.actuator.coulomb"] = { 40, 60 } }, command = CMD,
      t_end = 1, solver = one, workers = 2, outputs = { x1 = "max:a1.x", x2 = "max:a2.x", n = "stat:steps" } }
    for _, r in ipairs(st.rows) do
      assert.equal("ok", r.status, r.message)
      local sys = hyd.system(hyd.merge(TWO, { ["axes.a1.actuator.coulomb"] = r["axes.a1.actuator.coulomb"] }))
      local run = sys:simulate{ command = CMD, t_end = 1, solver = one }
      assert.equal(run:max("a1.x"), r.x1)
      assert.equal(run:max("a2.x"), r.x2)
      assert.equal(run.stats.steps, r.n)
      -- the entry acted: a1.x held tighter than the others takes more steps
      local plain = sys:simulate{ command = CMD, t_end = 1, solver = { atol = { x = 1e-6 } } }
      assert.is_true(r.n > plain.stats.steps)
    end
  end)

  it("refuses an entry no row's system has, and a bad value, by name", function()
    local function refused(frag, atol)
      helpers.raises(frag, hyd.sweep, { params = TWO, vary = { ["axes.a1.actuator.coulomb"] = { 40 } },
        command = CMD, t_end = 0.1, solver = { atol = atol }, outputs = { x = "max:a1.x" } })
    end
    refused("hyd.sweep: solver.atol: unknown state 'a1.xx'; did you mean a1.x?", { ["a1.xx"] = 1 })
    refused("hyd.sweep: solver.atol[\"a1.x\"] must be a finite number > 0", { ["a1.x"] = -1 })
  end)
end)
