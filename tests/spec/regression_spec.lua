-- regression_spec.lua: today's results stay today's. Every run of
-- tests/fixtures/regression_runs.lua is compared with the CSV written on main
-- before the single-owner refactor (tests/fixtures/make_regression.lua): the
-- position within 1e-9 in (issue 11), every other column within 1e-7 of its
-- own peak magnitude, the same rows and the same columns.
local helpers = require("helpers")
local hyd = require("hyd")
package.path = helpers.path("tests/fixtures/?.lua;") .. package.path
local runs = require("regression_runs")

local function read_csv(path)
  local f = assert(io.open(path, "r"))
  local header = f:read("l")
  local names, cols = {}, {}
  for field in header:gmatch("[^,]+") do
    local n = field:match("^(%S+)")
    names[#names + 1] = n
    cols[n] = {}
  end
  for line in f:lines() do
    local i = 0
    for v in line:gmatch("[^,]+") do
      i = i + 1
      local c = cols[names[i]]
      c[#c + 1] = assert(tonumber(v), v)
    end
  end
  f:close()
  return names, cols
end

describe("regression fixture", function()
  for _, r in ipairs(runs.list(hyd)) do
    it(r.name .. " matches the stored run", function()
      local names, want = read_csv(helpers.path("tests/fixtures/regression/" .. r.name .. ".csv"))
      local run = r.make()
      assert.are.equal("ok", run.status)
      assert.are.same(names, runs.columns(run))
      local x_tol = 1e-9 * (r.name:match("_si$") and 0.0254 or 1)
      for _, n in ipairs(names) do
        local got, exp = run:get(n), want[n]
        assert.are.equal(#exp, #got, n .. ": row count")
        local peak, worst = 0, 0
        for i = 1, #exp do
          peak = math.max(peak, math.abs(exp[i]))
          worst = math.max(worst, math.abs(got[i] - exp[i]))
        end
        local tol = n == "x" and x_tol or 1e-7 * math.max(peak, 1e-12)
        assert(worst <= tol, string.format("%s: column %s differs by %.3g (tolerance %.3g)",
          r.name, n, worst, tol))
      end
    end)
  end
end)
