-- double_rod_spec.lua: a through-rod cylinder, actuator.rod_cap (a rod on the cap
-- side too; 0 = the paper's single rod). ACAP = (pi/4)(bore^2 - rod_cap^2), so
-- with rod_cap = rod both areas are equal. Horizontal (no weight along the rod),
-- started at mid-stroke with a symmetric valve, lines and stops, the model is
-- symmetric under x -> L - x with the chambers swapped: a command +u extending
-- and -u retracting are mirror images, x(t) - L/2 = -(x'(t) - L/2), with equal
-- chamber pressures exchanged and the same supply flow.
require "helpers"
local hyd = require "hyd"
local S = hyd.signal

local function preset(rod_cap)
  local p = hyd.presets.tm101644()
  p.actuator.angle_deg = 0
  p.actuator.rod_cap = rod_cap
  p.actuator.x0 = p.actuator.length / 2       -- 8.5: midway between ALL 0.5 and AUL 16.5
  return p
end

local CMD = 0.3 * (S.step(0.05) - S.step(0.3))

-- rtol 1e-10: the error control weighs x and L - x differently (rtol |x|), so the
-- two runs take different steps; tight tolerances make that difference small.
local function mirror_error(p)
  local sys = hyd.system(p)
  local up = sys:simulate{ command = CMD, t_end = 0.8, solver = { rtol = 1e-10 } }
  local down = sys:simulate{ command = -1 * CMD, t_end = 0.8, solver = { rtol = 1e-10 } }
  local L = p.actuator.length
  local xu, xd = up:get("x"), down:get("x")
  local pcu, prd = up:get("pcap"), down:get("prod")
  local m, mp = 0, 0
  for i = 1, #xu do
    m = math.max(m, math.abs((xu[i] - L / 2) + (xd[i] - L / 2)))
    mp = math.max(mp, math.abs(pcu[i] - prd[i]))
  end
  return m, mp, up, down
end

describe("a double-rod cylinder (actuator.rod_cap = actuator.rod)", function()
  it("has equal areas: ACAP = AROD = (pi/4)(bore^2 - rod^2)", function()
    local d = hyd.system(preset(1.375)):derived()
    local a = math.pi / 4 * (2 ^ 2 - 1.375 ^ 2)
    assert.is.rel_near(a, d.acap, 1e-15)
    assert.is.rel_near(a, d.arod, 1e-15)
    -- horizontal: nothing to hold, so INITIAL splits the supply pressure evenly
    assert.is.near(1500, d.ipcap, 1e-9)
    assert.is.near(1500, d.iprod, 1e-9)
  end)

  it("extends at +u and retracts at -u as mirror images", function()
    local dx, dp, up, down = mirror_error(preset(1.375))
    print(string.format("\n  double rod: max |x_up - L/2 + x_down - L/2| = %.3g in, max |pcap_up - prod_down| = %.3g psi"
      .. " (stroke %.3f in each way)", dx, dp, up:max("x") - 8.5, 8.5 - down:min("x")))
    assert.is_true(up:max("x") - 8.5 > 3)                  -- a real stroke, not a rest
    assert.is_true(dx <= 1e-9)
    assert.is_true(dp <= 1e-5)
    assert.is.near(up:max("qsupg"), down:max("qsupg"), 1e-6)
  end)

  it("while the paper's single rod is not symmetric (the test can tell)", function()
    local dx = mirror_error(preset(0))
    assert.is_true(dx > 0.1)
  end)

  it("refuses rod_cap >= bore by name, with the value and the rule", function()
    for _, v in ipairs { 2, 2.5 } do
      local p = preset(v)
      local ok, err = pcall(hyd.system, p)
      assert.is_false(ok)
      assert.truthy(tostring(err):find(("actuator.rod_cap = %s: expected less than actuator.bore = 2.0"):format(v), 1, true), err)
    end
    local p = preset(-1)
    local ok, err = pcall(hyd.system, p)
    assert.is_false(ok)
    assert.truthy(tostring(err):find("actuator.rod_cap = -1: expected a finite number >= 0", 1, true), err)
  end)
end)
