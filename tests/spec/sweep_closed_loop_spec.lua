-- sweep_closed_loop_spec.lua: hyd.sweep with a reference and a controller instead
-- of a command: the rows equal the same closed-loop runs done one by one, for the
-- C PID on several workers and for a Lua controller (calling thread only).
local hyd = require("hyd")
local sweep = require("hyd.sweep")
local S = hyd.signal

local reference = 0.5 + 4 * S.step(0.05)
local pid = hyd.controller.pid{ kp = 0.45, ki = 0.6, kd = 0.001, rate_hz = 500 }
local outputs = { x_end = "final:x", x_max = "max:x", pcap_min = "min:pcap" }
local loads = { 1000, 2000, 3000 }

local function one_by_one(controller)
  local want = {}
  for i, w in ipairs(loads) do
    local p = hyd.presets.tm101644()
    p.actuator.weight_load = w
    local run = hyd.system(p):simulate{ reference = reference, controller = controller,
      t_end = 0.6, output_dt = 1e-3 }
    assert.are.equal("ok", run.status)
    local x = run:get("x")
    want[i] = { x_end = x[#x], x_max = (run:max("x")), pcap_min = (run:min("pcap")) }
  end
  return want
end

local function swept(controller, workers)
  return sweep{ vary = { ["actuator.weight_load"] = loads }, reference = reference,
    controller = controller, t_end = 0.6, output_dt = 1e-3, outputs = outputs, workers = workers }
end

describe("hyd.sweep in closed loop", function()
  it("gives the one-by-one runs exactly with the C PID, on 1 and 2 workers", function()
    local want = one_by_one(pid)
    for _, workers in ipairs { 1, 2 } do
      local st = swept(pid, workers)
      for i, row in ipairs(st.rows) do
        assert.are.equal("ok", row.status)
        for k, v in pairs(want[i]) do assert.are.equal(v, row[k], k .. " row " .. i) end
      end
    end
  end)

  it("runs a Lua controller on the calling thread and says so", function()
    local lua_pid = hyd.controller.lua_pid{ kp = 0.45, ki = 0.6, kd = 0.001, rate_hz = 500 }
    local want = one_by_one(lua_pid)
    local st = swept(lua_pid, 2)
    assert.are.equal(1, st.workers)
    assert.truthy(st.note and st.note:find("Lua", 1, true))
    for i, row in ipairs(st.rows) do
      for k, v in pairs(want[i]) do assert.are.equal(v, row[k], k .. " row " .. i) end
    end
  end)

  it("records a failing Lua controller in its row and completes", function()
    local bad = { rate_hz = 500, update = function(_, meas)
      if meas.x > 3 then error("too far") end
      return 0.3
    end }
    local st = swept(bad, 1)
    assert.are.equal(#loads, #st.rows)
    for _, row in ipairs(st.rows) do
      assert.are.equal("failed", row.status)
      assert.truthy(row.message:find("too far", 1, true))
    end
  end)

  it("refuses a command beside a controller, and a reference without one", function()
    assert.has_error(function()
      sweep{ vary = { ["actuator.weight_load"] = loads }, command = 0.1, reference = reference,
        controller = pid, outputs = outputs }
    end)
    assert.has_error(function()
      sweep{ vary = { ["actuator.weight_load"] = loads }, reference = reference, outputs = outputs }
    end)
  end)
end)

describe("hyd.sweep and units", function()
  -- SI studies work (sweep_si_spec.lua); other unit systems are refused.
  it("refuses a parameter set in units it does not know", function()
    local ok, err = pcall(sweep, { params = hyd.presets.tm101644{ units = "si" },
      vary = { ["valve.bandwidth_hz"] = { 25 } }, command = 0.1, outputs = outputs })
    assert.is_true(ok, err)
    local p = hyd.presets.tm101644()
    p.units = "cgs"
    ok, err = pcall(sweep, { params = p, command = 0.1, outputs = outputs })
    assert.is_false(ok)
    assert.truthy(err:find("expected \"si\" or \"in-lbf\"", 1, true), err)
  end)
end)
