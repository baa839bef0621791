-- robust_property_spec.lua: 1,000 random parameter sets around the preset, each
-- simulating case 1 (0.3 step at 0.2 s, back at 0.7 s, to 1 s). Every one must
-- either finish with finite outputs at every sample, or fail the documented way
-- (status "failed", a message with the time and CVODE's flag, finite rows up to
-- t_fail). Never a crash, never a NaN or infinity in a run.
--
-- The draw (seeded: the same 1,000 sets on every run): each physical field of
-- the preset is scaled by its own log-uniform factor in [0.5, 2]; the fields tied
-- by a cross-field rule are drawn as ratios so the rule holds by construction
-- (rod/bore, coulomb/stick_force, stroke limits inside the length, precharge
-- below supply). Unit constants (atm, g, gallon) stay fixed. A set the validator
-- still refuses is one whose supply cannot hold the load or whose static chamber
-- pressures leave [p_min, p_max]: it is physically infeasible, is counted, and
-- is replaced by the next draw. Seeds, counts and outcomes are printed.
local helpers = require("helpers")
local hyd = require "hyd"
local S = hyd.signal

local N = 1000
local SEED = 0x2b992ddfa23249d6
local case1 = 0.3 * (S.step(0.2) - S.step(0.7))
-- Bounds that keep a pathological draw from running long; hitting one is a
-- documented failure ("failed"), not a test failure.
local SOLVER = { max_steps = 20000, max_events = 2000 }

local rng = helpers.rng

-- spread = 2: each factor log-uniform in [0.5, 2].
local function draw(rand, spread)
  local function f() return spread ^ (2 * rand() - 1) end   -- log-uniform in [1/spread, spread]
  local p = hyd.presets.tm101644()
  local v, acc, pipe, sup, act, lim = p.valve, p.accumulator, p.piping, p.supply, p.actuator, p.limits
  v.rated_flow = v.rated_flow * f()
  v.rated_dp = v.rated_dp * f()
  v.deadband = v.deadband * f()
  v.bandwidth_hz = v.bandwidth_hz * f()
  if rand() < 0.25 then v.laminar_dp = 10 * f() end        -- the optional laminar law
  acc.volume = acc.volume * f()
  acc.gamma = math.min(2, 1 + (acc.gamma - 1) * f() ^ 0.5)  -- 1.28 .. 1.57 at spread 2
  for _, k in ipairs { "k_supply", "k_return", "k_cap", "k_rod" } do pipe[k] = pipe[k] * f() end
  sup.pressure = sup.pressure * f()
  sup.return_pressure = sup.return_pressure * f()
  p.fluid.bulk_modulus = p.fluid.bulk_modulus * f()
  act.length = act.length * f()
  act.bore = act.bore * f()
  act.rod = act.bore * math.min(0.9, (1.375 / 2) * f())       -- rod < bore
  act.weight_piston = act.weight_piston * f()
  act.weight_load = act.weight_load * f()
  act.viscous = act.viscous * f()
  act.stick_force = act.stick_force * f()
  act.coulomb = act.stick_force * math.min(1, (50 / 75) * f())  -- coulomb <= stick_force
  if rand() < 0.25 then act.leakage = 0.01 * f() end         -- the listing's seal leakage
  act.stroke_min = math.min(0.5 * f(), 0.2 * act.length)      -- 0.25 .. 1 in at spread 2
  act.stroke_max = act.length - math.min(0.5 * f(), 0.2 * act.length)  -- short of the end
  act.x0 = act.length * rand() * 0.5                          -- anywhere in the lower half
  if rand() < 0.25 then act.end_stop = "inelastic" end
  local pabs = sup.pressure + p.constants.atm
  acc.precharge = math.min(acc.precharge * f(), 0.95 * pabs) -- below the supply
  lim.p_min = lim.p_min * f()
  lim.p_max = lim.p_max * f()
  return p
end

-- math.huge as an upvalue: busted runs specs in an environment where every global
-- lookup is slow, and this runs for every cell of every run.
local HUGE = math.huge
local function finite(x) return x == x and x ~= HUGE and x ~= -HUGE end

-- nil, or a description of the first problem with the run.
local function check(run)
  local cols = run:columns()
  for _, c in ipairs(cols) do
    for i, x in ipairs(run:get(c)) do
      if not finite(x) then return ("%s[%d] = %s"):format(c, i, tostring(x)) end
    end
  end
  local t = run:get("t")
  if run.status == "ok" then
    if #run ~= 1001 then return "ok with " .. #run .. " rows" end
    if t[#t] ~= 1.0 then return "ok but ends at t = " .. t[#t] end
    return nil
  elseif run.status == "failed" then
    local msg = run.message or ""
    if not msg:match("at t = [%d%.e%-%+]+ s") or type(run.flag) ~= "number" then
      return "failed without time and flag: " .. msg
    end
    if type(run.t_fail) ~= "number" or #run < 1 or t[#t] > run.t_fail + 1e-12 then
      return "failed with rows past t_fail"
    end
    return nil
  end
  return "status " .. tostring(run.status)
end

-- n valid sets drawn with the spread; prints and checks the outcomes.
local function property(n, spread, seed)
  local rand = rng(seed)
  local ran, ok, failed, infeasible = 0, 0, 0, 0
  local reasons, problems = {}, {}
  local t0 = os.clock()
  while ran < n do
    local p = draw(rand, spread)
    local valid, why = hyd.params.validate(p)
    if not valid then
      -- the draw keeps every other rule by construction
      assert(why:match("^initial %a+ pressure"), "the draw broke a rule: " .. why)
      infeasible = infeasible + 1
      assert(infeasible < 10 * n, "the draw is mostly infeasible")
    else
      ran = ran + 1
      local run = hyd.system(p):simulate { command = case1, t_end = 1.0, output_dt = 1e-3, solver = SOLVER }
      local bad = check(run)
      if bad then
        problems[#problems + 1] = ("set %d: %s"):format(ran, bad)
      elseif run.status == "ok" then
        ok = ok + 1
      else
        failed = failed + 1
        local kind = run.message:match("^solver failed at t = [^:]*: (.-) ?[%d=]") or run.message
        reasons[kind] = (reasons[kind] or 0) + 1
      end
      run:close()
    end
  end
  local lines = {}
  for k, count in pairs(reasons) do lines[#lines + 1] = ("%d x %s"):format(count, k) end
  table.sort(lines)
  print(("robust_property: seed 0x%x, factors in [1/%g, %g]: %d sets simulated (%d draws refused "
    .. "as infeasible): %d ok, %d failed%s; %.1f s"):format(seed, spread, spread, ran, infeasible,
    ok, failed, #lines > 0 and (" [" .. table.concat(lines, "; ") .. "]") or "", os.clock() - t0))
  assert.are.same({}, problems)
  assert.are.equal(n, ok + failed)
end

describe("random parameter sets around the preset (case 1)", function()
  it("1,000 sets, factors in [0.5, 2]: each finishes with finite outputs or fails the documented way", function()
    property(N, 2, SEED)
  end)

  it("300 sets, factors in [0.1, 10]: the same, with the failure path exercised", function()
    property(300, 10, SEED + 1)
  end)
end)
