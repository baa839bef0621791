-- dynlib_spec.lua: cminpack and NLopt are loaded on first use (src/sim/dynlib.c):
-- a script that never fits or optimises maps neither library; hyd.core.lsq (what
-- hyd.fit runs) maps cminpack and hyd.optimize maps NLopt, each only when used.
local helpers = require("helpers")

local CHILD = [[
local hyd = require "hyd"
local function maps(pat)
  for l in io.lines("/proc/self/maps") do if l:find(pat, 1, true) then return true end end
  return false
end
local out = { maps("libcminpack"), maps("libnlopt") }
local sys = hyd.system(hyd.presets.tm101644())
sys:simulate{ command = 0.1, t_end = 0.01, output_dt = 1e-3 }
out[#out + 1] = maps("libcminpack")
out[#out + 1] = maps("libnlopt")
-- y = a x fitted to y = 2 x
local fit = hyd.core.lsq{ m = 3, x0 = { 1 }, lo = { 0 }, hi = { 5 }, f = function(what, p)
  if what == "residuals" then return { p[1] - 2, 2 * p[1] - 4, 3 * p[1] - 6 } end
  if what == "jacobian" then return { { 1, 2, 3 } } end
end }
out[#out + 1] = maps("libcminpack")
out[#out + 1] = maps("libnlopt")
local opt = hyd.optimize{ f = function(x) return (x[1] - 1) ^ 2 end, x0 = { 0 }, lo = { -2 },
  hi = { 2 }, xtol = 1e-10 }
out[#out + 1] = maps("libnlopt")
for i, v in ipairs(out) do out[i] = tostring(v) end
print(table.concat(out, " "), string.format("%.6f %.6f", fit.x[1], opt.x[1]))
]]

describe("cminpack and NLopt", function()
  it("are mapped only when hyd.fit's least squares and hyd.optimize first run", function()
    local script = helpers.tmpdir() .. "/child.lua"
    helpers.write(script, CHILD)
    local r = helpers.hydlua({ script })
    assert.are.equal(0, r.code, r.stderr)
    assert.are.equal("false false false false true false true\t2.000000 1.000000\n", r.stdout)
  end)
end)
