-- unknown_names_spec.lua: an unknown name among many valid ones (solver.atol's
-- keys, sys:sensitivity's parameter paths, well over a hundred) keeps its "did
-- you mean"; without one, the message lists the nearest few names, how many more
-- and where the whole list is, not every name. Short lists stay whole.
local hyd = require("hyd")
local helpers = require("helpers")

local P = hyd.presets.tm101644()

local function message(f, o)
  local ok, err = pcall(function() local r = f(o); return r end)
  assert.is_false(ok, "expected an error")
  return tostring(err)
end

describe("an unknown name among many", function()
  -- the valid names, from the C tables
  local nstate, npath = #hyd.states, #hyd.params.schema

  it("keeps the did-you-mean and otherwise lists the nearest few and where the rest are", function()
    local sys = hyd.system(P)
    local err = helpers.raises("solver.atol: unknown option 'xdt'; did you mean xdot?", sys.simulate, sys,
      { command = 0.1, t_end = 0.01, solver = { atol = { xdt = 1 } } })
    assert.is_nil(err:find("expected one of", 1, true))
    err = helpers.raises("solver.atol: unknown option 'qqqq' (expected one of ", sys.simulate, sys,
      { command = 0.1, t_end = 0.01, solver = { atol = { qqqq = 1 } } })
    local shown = err:match("expected one of (.-) and %d+ more; see hyd%.states%)")
    assert.truthy(shown, err)
    local n = select(2, shown:gsub("[^,]+", ""))
    assert.is_true(n >= 1 and n < nstate, err)
    assert.equal(nstate - n, tonumber(err:match(" and (%d+) more")))
    assert.is_true(#err < 200, err)
    -- the same for a study's solver, and sys:sensitivity's parameter paths
    err = message(hyd.sweep, { params = P, vary = { ["valve.bandwidth_hz"] = { 20 } }, command = 0.1, t_end = 0.01, solver = { atol = { qqqq = 1 } } })
    assert.truthy(err:find("hyd.sweep: solver.atol: unknown option 'qqqq' (expected one of ", 1, true), err)
    assert.truthy(err:find(" more; see hyd.states)", 1, true), err)
    err = helpers.raises("sensitivity: unknown parameter 'valve.zzzzzz' (expected one of valve.", sys.sensitivity,
      sys, { command = 0.1, t_end = 0.01, params = { "valve.zzzzzz" } })
    assert.truthy(err:find(" more; see hyd.params.schema)", 1, true), err)
    local more = tonumber(err:match(" and (%d+) more"))
    assert.is_true(more > 0 and more < npath, err)
    assert.is_true(#err < 250, err)
  end)

  it("lists every name when they are few", function()
    local sys = hyd.system(P)
    local err = helpers.raises("simulate: unknown option 'qqqq' (expected one of ", sys.simulate, sys,
      { command = 0.1, qqqq = 1 })
    assert.is_nil(err:find(" more", 1, true), err)
    for _, k in ipairs { "command", "t_end", "solver", "load_force" } do
      assert.truthy(err:find(k, 1, true), err)
    end
  end)
end)
