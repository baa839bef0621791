-- linear_si_spec.lua: trim and linearize on a system given in SI: x in metres, the
-- operating point and matrices in SI, the same poles as the inch-lbf system.
local hyd = require("hyd")

local M_PER_IN, PA_PER_PSI = 0.0254, 4.4482216152605 / 0.0254 ^ 2
local ip = hyd.system(hyd.presets.tm101644())
local si = hyd.system(hyd.presets.tm101644{ units = "si" })

describe("linear analysis of an SI system", function()
  it("trims at a position in metres and answers in SI", function()
    local a, b = ip:trim{ x = 8.5 }, si:trim{ x = 8.5 * M_PER_IN }
    assert.is.near(a.x * M_PER_IN, b.x, 1e-15)
    assert.is.near(a.pcap * PA_PER_PSI, b.pcap, 1e-6)
    assert.is.near(a.prod * PA_PER_PSI, b.prod, 1e-6)
  end)

  it("has the inch-lbf system's poles and an SI velocity gain", function()
    for _, paper in ipairs { false, true } do
      local a = ip:linearize{ x = 8.5, paper_assumptions = paper }
      local b = si:linearize{ x = 8.5 * M_PER_IN, paper_assumptions = paper }
      assert.are.equal("si", b.units)
      for i, p in ipairs(a.poles) do
        assert.is.near(p.re, b.poles[i].re, 1e-9 * (1 + math.abs(p.re)))
        assert.is.near(p.im, b.poles[i].im, 1e-9 * (1 + math.abs(p.im)))
      end
      assert.is.near(a.velocity_gain * M_PER_IN, b.velocity_gain, 1e-12 * (1 + a.velocity_gain))
    end
  end)

  it("gives X/Ycmd in metres per unit command", function()
    local a = ip:linearize{ x = 8.5, paper_assumptions = true }:bode{ 1, 10 }
    local b = si:linearize{ x = 8.5 * M_PER_IN, paper_assumptions = true }:bode{ 1, 10 }
    for i = 1, 2 do
      assert.is.near(a.x.mag_db[i] + 20 * math.log(M_PER_IN, 10), b.x.mag_db[i], 1e-9)
      assert.is.near(a.x.phase_deg[i], b.x.phase_deg[i], 1e-9)
    end
  end)

  it("says which units an out-of-stroke position was given in", function()
    local ok, err = pcall(si.trim, si, { x = 8.5 })
    assert.is_false(ok)
    assert.truthy(err:find("outside the stroke", 1, true))
    assert.truthy(err:find("8.5 m as given to this SI system", 1, true))
  end)
end)
