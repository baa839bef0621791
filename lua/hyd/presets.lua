-- hyd.presets: parameter sets. tm101644() is NASA TM-101644's system: the
-- listing's CONSTANT lines with the three values where Table I differs (leakage,
-- moving mass, valve bandwidth), because section 4's results and story need
-- them; { variant = "listing" } is the listing exactly as printed.
local M = {}

local VARIANTS = { table1 = true, listing = true }

function M.tm101644(opts)
  opts = opts or {}
  if type(opts) ~= "table" then
    error("hyd.presets.tm101644: options must be a table, got " .. type(opts), 2)
  end
  require("hyd.options").check(opts, { "variant", "units" }, "hyd.presets.tm101644")
  -- units = "si": the same set in SI (hyd.units.params_to_si)
  if opts.units ~= nil and opts.units ~= "si" and opts.units ~= "in-lbf" then
    error(string.format("hyd.presets.tm101644: units = %s: expected \"si\" or \"in-lbf\"",
      tostring(opts.units)), 2)
  end
  if opts.units == "si" then
    return require("hyd.units").params_to_si(M.tm101644{ variant = opts.variant })
  end
  local variant = opts.variant or "table1"
  if not VARIANTS[variant] then
    error(string.format("hyd.presets.tm101644: variant = %q: expected \"table1\" or \"listing\"",
      tostring(variant)), 2)
  end
  local listing = variant == "listing"
  -- order 1: the listing's first-order spool; wn_hz, zeta serve order 2 only, and
  -- rate_limit = 0 is none
  local valve = { rated_flow = 40.0, rated_dp = 1000.0, deadband = 0.02, laminar_dp = 0.0,
    order = 1, wn_hz = 0.0, zeta = 0.0, rate_limit = 0.0 }
  if listing then valve.tau = 0.006 else valve.bandwidth_hz = 25.0 end
  return {
    name = "tm101644",
    variant = variant,
    valve = valve,
    accumulator = { volume = 5.0, precharge = 1800.0, gamma = 1.4 },
    piping = { k_supply = 0.0125, k_return = 0.0125, k_cap = 0.0125, k_rod = 0.0125 },
    supply = { pressure = 3000.0, return_pressure = 25.0, kind = "accumulator" },
    -- supply.kind = "pump" only: a 12 gpm pump (flow, or displacement x speed),
    -- a 20 in^3 pressure line, relief cracking at 3000 psig, full flow at 3200
    pump = { flow = 12.0, displacement = 0.0, speed_rpm = 0.0, node_volume = 20.0, accumulator = "none",
      compensator_pressure = 0.0, compensator_band = 0.0, compensator_tau = 0.0 },   -- 0: fixed displacement
    relief = { crack_pressure = 3000.0, full_flow_pressure = 3200.0 },
    -- a MIL-H-5606-like oil near 40 degC: 849.6 kg/m^3, 14.0 cSt (docs/MODEL.md 13); the
    -- density and viscosity serve only lines given as segments (piping.supply = { ... })
    fluid = { bulk_modulus = 100000.0, density = 7.95e-5, viscosity = 0.0217 },
    actuator = {
      kind = "linear",                                -- the paper's cylinder
      length = 17.0, bore = 2.0, rod = 1.375,
      -- Table I: 2050 lbm of piston and load; the listing: WACTR 500 + WLOAD 2000.
      weight_piston = listing and 500.0 or 50.0, weight_load = 2000.0,
      angle_deg = 90.0,                               -- vertical, extending upward
      rod_cap = 0.0,                                  -- single rod
      viscous = 50.0, stick_force = 75.0, coulomb = 50.0,
      stribeck_velocity = 0.0,                        -- constant Coulomb friction
      leakage = listing and 0.01 or 0.0,              -- Table I: Kq_act 0.0
      stroke_min = 0.5, stroke_max = 16.5, x0 = 0.0,
      end_stop = "listing",
      stop_stiffness = 0.0, stop_damping = 0.0,      -- for end_stop = "compliant"
    },
    -- a hydraulic motor's fields, for actuator.kind = "rotary" (all 0 for a cylinder)
    motor = { displacement = 0.0, inertia = 0.0, viscous = 0.0, coulomb = 0.0, stick_torque = 0.0,
      volume_a = 0.0, volume_b = 0.0, angle_min = 0.0, angle_max = 0.0, theta0 = 0.0 },
    load = { spring_rate = 0.0, spring_x0 = 0.0, damping = 0.0 },   -- none in the paper
    limits = { p_min = 5.0, p_max = 5000.0 },
    constants = { atm = 14.7, g = 386.4, in3_per_gal = 231.0, in3s_per_gpm = 3.85 },
  }
end

-- The paper's three servovalve commands (Table I, the listing's YCMD lines) with
-- the time the valve is back at neutral and the run length the scripts use.
function M.tm101644_cases()
  local S = require("hyd.signal")
  return {
    { name = "case1", figure = 3, what = "step", t_end = 1.0, t_open = 0.2, t_hold = { 0.25, 0.7 }, t_close = 0.7,
      command = 0.3 * (S.step(0.2) - S.step(0.7)) },
    { name = "case2", figure = 4, what = "steep ramp", t_end = 1.0, t_open = 0.2, t_hold = { 0.4, 0.6 }, t_close = 0.8,
      command = 1.5 * (S.ramp(0.2) - S.ramp(0.4) - S.ramp(0.6) + S.ramp(0.8)) },
    { name = "case3", figure = 5, what = "shallow ramp", t_end = 1.5, t_open = 0.1, t_hold = { 0.6, 0.7 }, t_close = 1.2,
      command = 0.6 * (S.ramp(0.1) - S.ramp(0.6) - S.ramp(0.7) + S.ramp(1.2)) },
  }
end

return M
