-- linear_solver_spec.lua: solver.linear_solver = "auto" | "dense" | "band" | "sparse"
-- (src/sim/linsol.c): a system with long segmented lines gives the same run with
-- each (within the solver's tolerance, event for event, and a Jacobian costs
-- fewer right-hand sides than dense's one per state), "auto" leaves the paper's
-- system on dense bit for bit, and the option is refused by name.
local hyd = require "hyd"
local helpers = require "helpers"
local S = hyd.signal
local maxdiff = helpers.maxdiff

local case1 = 0.3 * (S.step(0.2) - S.step(0.7))
local case2 = 1.5 * (S.ramp(0.2) - S.ramp(0.4) - S.ramp(0.6) + S.ramp(0.8))

-- every line of the preset (the schema's piping sub-tables) as 20 ft of 1/2 in tube
local function lined(nseg)
  local p = hyd.presets.tm101644()
  for _, line in ipairs { "supply", "return", "cap", "rod" } do
    p.piping[line] = { length = 240.0, diameter = 0.5, segments = nseg }
  end
  return hyd.system(p)
end

local function run(sys, cmd, t_end, ls, method)
  local r = sys:simulate{ command = cmd, t_end = t_end, output_dt = 1e-3,
                          solver = { method = method, linear_solver = ls } }
  assert.are.equal("ok", r.status, r.message)
  return r
end

describe("solver.linear_solver", function()
  it("gives the same run with dense, band and sparse on four 8-segment lines", function()
    local sys = lined(8)
    for _, c in ipairs { { case1, 1.0, "bdf" }, { case2, 1.2, "bdf" }, { case1, 1.0, "adams" } } do
      local dense = run(sys, c[1], c[2], "dense", c[3])
      for _, ls in ipairs { "band", "sparse" } do
        local r = run(sys, c[1], c[2], ls, c[3])
        -- rtol 1e-6 (atol 1e-6 in, 1e-3 psi): 1e-4 in and 1 psi between two runs
        assert.is_true(maxdiff(dense, r, "x") < 1e-4, ls .. " x")
        assert.is_true(maxdiff(dense, r, "pcap") < 1.0, ls .. " pcap")
        assert.is_true(maxdiff(dense, r, "psrvp") < 1.0, ls .. " psrvp")
        assert.are.equal(dense.stats.events, r.stats.events)
        -- one right-hand side per colour of the Jacobian's columns, not per state
        assert.is_true(r.stats.lin_rhs_evals / r.stats.jac_evals
          < dense.stats.lin_rhs_evals / dense.stats.jac_evals / 2, ls)
      end
    end
  end)

  it("auto keeps the paper's system on dense, bit for bit", function()
    local sys = hyd.system(hyd.presets.tm101644())
    local a, d = run(sys, case2, 1.2, nil), run(sys, case2, 1.2, "dense")
    for _, name in ipairs(a:columns()) do assert.are.equal(0, maxdiff(a, d, name), name) end
    assert.are.same(d.stats, a.stats)
  end)

  it("auto takes the structure on the largest system (4 x 16 segments)", function()
    local sys = lined(16)
    local a, sp = run(sys, case1, 1.0, "auto"), run(sys, case1, 1.0, "sparse")
    assert.are.same(sp.stats, a.stats)
    assert.are.equal(0, maxdiff(a, sp, "x"))
  end)

  it("is refused by name when wrong", function()
    local sys = hyd.system(hyd.presets.tm101644())
    local function sim(solver)
      return function() return sys:simulate{ command = case1, t_end = 0.01, solver = solver } end
    end
    helpers.raises('simulate: solver: linear_solver must be "auto", "dense", "band" or "sparse", '
      .. 'got spars; did you mean sparse?', sim { linear_solver = "spars" })
    helpers.raises('linear_solver must be "auto", "dense", "band" or "sparse", got klu',
      sim { linear_solver = "klu" })
    helpers.raises('linear_solver must be "auto", "dense", "band" or "sparse", got 1',
      sim { linear_solver = 1 })
    helpers.raises("unknown option 'linear_solvr'; did you mean linear_solver?",
      sim { linear_solvr = "band" })
    helpers.raises('sensitivity: solver: linear_solver must be "auto", "dense", "band" or "sparse", '
      .. 'got spars; did you mean sparse?', sys.sensitivity, sys, { command = case1, t_end = 0.01,
        params = { "fluid.bulk_modulus" }, solver = { linear_solver = "spars" } })
    for _, m in ipairs { "rk4", "erk" } do
      helpers.raises('solver: linear_solver is used only by methods "bdf" and "adams" (method "'
        .. m .. '" solves no linear systems)', sim { method = m, linear_solver = "band" })
    end
  end)
end)
