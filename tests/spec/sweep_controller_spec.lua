-- sweep_controller_spec.lua: studies that vary controller gains ("controller.kp",
-- hyd.paths) beside the hardware: each row equals the closed-loop run done by hand
-- with that PID, bad gains fail their row naming the gain, and the paths are
-- refused by name when unknown or without a PID; core.sweep's keep returns whole
-- columns equal to the run's.
local hyd = require("hyd")
local helpers = require("helpers")
local S = hyd.signal

local ref = 0.5 + 3 * S.step(0.05)
local pid = hyd.controller.pid{ kp = 0.45, ki = 0.6, kd = 0.001, rate_hz = 500 }

local function by_hand(kp, ki, weight)
  local p = hyd.presets.tm101644()
  p.actuator.weight_load = weight
  return hyd.system(p):simulate{ reference = ref, t_end = 0.5, output_dt = 1e-3,
    controller = hyd.controller.pid{ kp = kp, ki = ki, kd = 0.001, rate_hz = 500 } }
end

describe("hyd.sweep over controller gains", function()
  it("gives each row its own PID: the rows equal the runs by hand, on two workers", function()
    local st = hyd.sweep{ reference = ref, controller = pid, t_end = 0.5, output_dt = 1e-3, workers = 2,
      vary = { { "controller.kp", { 0.3, 0.6 } }, { "controller.ki", { 0, 1.2 } },
        { "actuator.weight_load", { 1000, 2000 } } },
      outputs = { x_max = "max:x", x_end = "final:x" } }
    assert.are.equal(8, #st)
    local distinct = {}
    for _, r in ipairs(st.rows) do
      assert.are.equal("ok", r.status)
      local run = by_hand(r["controller.kp"], r["controller.ki"], r["actuator.weight_load"])
      assert.are.equal(run:max("x"), r.x_max)
      local x = run:get("x")
      assert.are.equal(x[#x], r.x_end)
      distinct[r.x_end] = true
    end
    local n = 0
    for _ in pairs(distinct) do n = n + 1 end
    assert.are.equal(8, n)     -- every gain mattered: no row ran the study's own PID
    assert.are.equal("1/in", st:unit("controller.kp"))
    assert.are.equal("1/(in s)", st:unit("controller.ki"))
  end)

  it("fails the row of a bad gain, naming it, and runs the others", function()
    local st = hyd.sweep{ reference = ref, controller = pid, t_end = 0.2, output_dt = 1e-3,
      vary = { ["controller.kp"] = { 0.4, -1 } }, outputs = { x_end = "final:x" } }
    assert.are.equal("ok", st.rows[1].status)
    assert.are.equal("failed", st.rows[2].status)
    assert.matches("^hyd.controller.pid: kp = %-1", st.rows[2].message)
  end)

  it("draws gains in a Monte Carlo study", function()
    local st = hyd.montecarlo{ reference = ref, controller = pid, t_end = 0.2, output_dt = 1e-3, samples = 3,
      draw = { ["controller.kp"] = hyd.dist.uniform(0.3, 0.6) }, outputs = { x_end = "final:x" } }
    for _, r in ipairs(st.rows) do
      assert.are.equal("ok", r.status)
      local p = hyd.presets.tm101644()
      local run = hyd.system(p):simulate{ reference = ref, t_end = 0.2, output_dt = 1e-3,
        controller = hyd.controller.pid{ kp = r["controller.kp"], ki = 0.6, kd = 0.001, rate_hz = 500 } }
      local x = run:get("x")
      assert.are.equal(x[#x], r.x_end)
    end
  end)

  it("refuses unknown controller paths and controller paths without a PID", function()
    helpers.raises("unknown controller path \"controller.kpp\"", hyd.sweep, { reference = ref, controller = pid,
      vary = { ["controller.kpp"] = { 1 } }, outputs = { a = "max:x" } })
    helpers.raises("did you mean kp?", hyd.sweep, { reference = ref, controller = pid,
      vary = { ["controller.kpp"] = { 1 } }, outputs = { a = "max:x" } })
    helpers.raises("\"controller.kp\" needs controller = hyd.controller.pid{...} (got no controller)",
      hyd.sweep, { command = 0.1, vary = { ["controller.kp"] = { 1 } }, outputs = { a = "max:x" } })
    local lua_ctl = hyd.controller.lua_pid{ kp = 0.4 }
    helpers.raises("(got a Lua controller)", hyd.sweep, { reference = ref, controller = lua_ctl,
      vary = { ["controller.kp"] = { 1 } }, outputs = { a = "max:x" } })
  end)
end)

describe("core.sweep keep", function()
  it("returns the kept columns sample by sample, equal to the run's", function()
    local p = hyd.presets.tm101644()
    local cmd = 0.3 * (S.step(0.1) - S.step(0.3))
    local res = hyd.core.sweep({ p, p }, { command = cmd, t_end = 0.5, output_dt = 1e-3,
      keep = { "t", "x", "pcap" }, workers = 2 })
    local run = hyd.system(p):simulate{ command = cmd, t_end = 0.5, output_dt = 1e-3 }
    for _, r in ipairs(res) do
      assert.are.equal("ok", r.status)
      assert.are.same(run:get("t"), r.series[1])
      assert.are.same(run:get("x"), r.series[2])
      assert.are.same(run:get("pcap"), r.series[3])
    end
    helpers.raises("unknown column", hyd.core.sweep, { p }, { command = cmd, keep = { "xx" } })
  end)
end)
