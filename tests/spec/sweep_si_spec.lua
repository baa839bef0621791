-- sweep_si_spec.lua: hyd.sweep and hyd.montecarlo on a parameter set in SI
-- (units = "si"): the varied values are in SI, each row equals the in-lbf study's
-- row converted with the column table's factors, and each value equals what
-- sys:simulate gives for that SI set, exactly; reductions and CSV headers carry
-- SI units; columns only SI runs have are refused in an in-lbf study.
local hyd = require "hyd"
local sweep = require "hyd.sweep"
local helpers = require "helpers"
local S = hyd.signal

local IN = 0.0254
local PSI = 4.4482216152605 / IN ^ 2
local LBF = 4.4482216152605
local cmd = 0.3 * (S.step(0.05) - S.step(0.3))
local bores = { 2.5, 3.0, 3.5 }             -- in
local outputs = { { "x_peak", "max:x" }, { "pcap_peak", "max:pcap" }, { "q_abs", "absmax:qcap" },
  { "xdot_mean", "mean:xdot" }, { "x_at", "at:0.2345:x" }, { "f_end", "final:ftotl" },
  { "t_peak", "tmax:x" }, { "steps", "stat:steps" } }
local FACTOR = { x_peak = IN, pcap_peak = PSI, q_abs = IN ^ 3, xdot_mean = IN, x_at = IN,
  f_end = LBF, t_peak = 1, steps = 1 }

local function si_values(list)
  local out = {}
  for i, v in ipairs(list) do out[i] = v * IN end
  return out
end

local function near(want, got, rel)
  assert.truthy(math.abs(got - want) <= rel * math.abs(want) + 1e-300,
    string.format("expected %.17g, got %.17g", want, got))
end

describe("a study on an SI parameter set", function()
  local ip = sweep{ vary = { ["actuator.bore"] = bores }, command = cmd, t_end = 0.5,
    outputs = outputs, workers = 2, progress = false }
  local si = sweep{ params = hyd.presets.tm101644{ units = "si" },
    vary = { ["actuator.bore"] = si_values(bores) }, command = cmd, t_end = 0.5,
    outputs = outputs, workers = 2, progress = false }

  it("gives the in-lbf study's rows, converted", function()
    assert.are.equal(#bores, #si.rows)
    for i, row in ipairs(si.rows) do
      assert.are.equal("ok", row.status, row.message)
      assert.are.equal(bores[i] * IN, row["actuator.bore"])
      for _, o in ipairs(outputs) do
        near(ip.rows[i][o[1]] * FACTOR[o[1]], row[o[1]], 1e-12)
      end
    end
    -- the bore matters: the peak position moves with it
    assert.truthy(si.rows[1].x_peak > si.rows[3].x_peak + 0.01)
  end)

  it("equals sys:simulate on the same SI set, exactly", function()
    for i, row in ipairs(si.rows) do
      local p = hyd.presets.tm101644{ units = "si" }
      p.actuator.bore = bores[i] * IN
      local run = hyd.system(p):simulate{ command = cmd, t_end = 0.5 }
      assert.are.equal(run:max("x"), row.x_peak)
      assert.are.equal(run:max("pcap"), row.pcap_peak)
      assert.are.equal(run:at(0.2345, "x"), row.x_at)
      local f = run:get("ftotl")
      assert.are.equal(f[#f], row.f_end)
      local _, t = run:max("x")
      assert.are.equal(t, row.t_peak)
    end
  end)

  it("reports SI units, in the CSV header too", function()
    assert.are.equal("m", si:unit("actuator.bore"))
    assert.are.equal("m", si:unit("x_peak"))
    assert.are.equal("Pa", si:unit("pcap_peak"))
    assert.are.equal("m^3/s", si:unit("q_abs"))
    assert.are.equal("N", si:unit("f_end"))
    assert.are.equal("s", si:unit("t_peak"))
    assert.are.equal("in", ip:unit("x_peak"))
    local path = helpers.tmpdir() .. "/si_study.csv"
    si:write_csv(path)
    local head = helpers.read(path):match("^[^\n]*")
    assert.truthy(head:find("actuator.bore [m],x_peak [m],pcap_peak [Pa]", 1, true), head)
  end)

  it("reduces the L/min columns only SI runs have, and refuses them in an in-lbf study", function()
    local st = sweep{ params = hyd.presets.tm101644{ units = "si" }, command = cmd, t_end = 0.5,
      outputs = { q = "absmax:qcap_lpm", qm3 = "absmax:qcap" }, progress = false }
    assert.are.equal("L/min", st:unit("q"))
    near(st.rows[1].qm3 * 1000 * 60, st.rows[1].q, 1e-12)
    local ok, err = pcall(sweep, { command = cmd, t_end = 0.5, outputs = { q = "max:qcap_lpm" } })
    assert.is_false(ok)
    assert.truthy(err:find("qcap_lpm", 1, true) and err:find("only in SI runs", 1, true), err)
  end)

  it("core.sweep names a bad units option", function()
    local ok, err = pcall(hyd.core.sweep, {}, { command = 0.1, units = "cgs" })
    assert.is_false(ok)
    assert.truthy(err:find('units must be "in-lbf" or "si", got cgs', 1, true), err)
  end)

  it("fails a row whose SI value is invalid with the SI value in the message", function()
    local st = sweep{ params = hyd.presets.tm101644{ units = "si" },
      vary = { ["actuator.rod"] = { 1.0 * IN, 5.0 * IN } }, command = cmd, t_end = 0.1, progress = false,
      outputs = { x = "max:x" } }
    assert.are.equal("ok", st.rows[1].status)
    assert.are.equal("failed", st.rows[2].status)
    assert.truthy(st.rows[2].message:find("in SI", 1, true), st.rows[2].message)
  end)

  it("runs a Monte Carlo study with draws in SI", function()
    local p = hyd.presets.tm101644{ units = "si" }
    local w = p.actuator.weight_load
    local st = hyd.montecarlo{ params = p, samples = 3, seed = 7, command = cmd, t_end = 0.5,
      draw = { ["actuator.weight_load"] = hyd.dist.uniform(0.8 * w, 1.2 * w) },
      outputs = { x_peak = "max:x" }, progress = false }
    assert.are.equal("N", st:unit("actuator.weight_load"))
    for _, row in ipairs(st.rows) do
      local q = hyd.presets.tm101644{ units = "si" }
      q.actuator.weight_load = row["actuator.weight_load"]
      assert.are.equal(hyd.system(q):simulate{ command = cmd, t_end = 0.5 }:max("x"), row.x_peak)
    end
  end)

  it("closes the loop in SI: reference in m, gains per m, measurements in SI", function()
    local loads = { 1000, 2000 }                 -- lbf
    local pid_in = hyd.controller.pid{ kp = 0.45, ki = 0.6 }
    local pid_si = hyd.controller.pid{ kp = 0.45 / IN, ki = 0.6 / IN }
    local o = { { "x_peak", "max:x" }, { "u_max", "max:u" }, { "ref_end", "final:ref" } }
    local a = sweep{ vary = { ["actuator.weight_load"] = loads }, reference = 0.5 + 4 * S.step(0.05),
      controller = pid_in, t_end = 0.4, outputs = o, progress = false }
    local si_loads = { loads[1] * LBF, loads[2] * LBF }
    local b = sweep{ params = hyd.presets.tm101644{ units = "si" },
      vary = { ["actuator.weight_load"] = si_loads }, reference = 0.5 * IN + 4 * IN * S.step(0.05),
      controller = pid_si, t_end = 0.4, outputs = o, progress = false }
    for i = 1, 2 do
      assert.are.equal("ok", b.rows[i].status, b.rows[i].message)
      near(a.rows[i].x_peak * IN, b.rows[i].x_peak, 1e-9)
      near(a.rows[i].u_max, b.rows[i].u_max, 1e-9)
      near(a.rows[i].ref_end * IN, b.rows[i].ref_end, 1e-15)
    end
    assert.are.equal("m", b:unit("ref_end"))
    local ok, err = pcall(sweep, { command = cmd, t_end = 0.1, outputs = { u = "max:u" } })
    assert.is_false(ok)
    assert.truthy(err:find("only in closed-loop runs", 1, true), err)
  end)
end)
