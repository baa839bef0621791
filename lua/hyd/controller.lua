-- hyd.controller: closed-loop position controllers for
--   sys:simulate{ reference = sig, controller = ctl, ... }
-- A controller is sampled like a digital one: at t_k = k / rate_hz (k = 0, 1, ...)
-- the solver stops, the controller reads the reference and the measurements and
-- returns the servovalve command (a fraction of full opening, as `command` in open
-- loop), which is held until the next sample (zero-order hold). The right-hand
-- side stays smooth between samples; the run gains the columns `ref` (the
-- reference) and `u` (the held controller output, = ycmd).
--
--   controller.pid{ kp, ki = 0, kd = 0, rate_hz = 1000, out_min = -1, out_max = 1,
--                   anti_windup = true, d_filter_hz = nil }
--     The PID in C (src/sim/controller.h gives the difference equations):
--     e = ref - x, u = clamp(kp e + I + D, out_min, out_max) with
--     I_k = I_{k-1} + ki e_k / rate_hz (not integrated while the output is
--     saturated and e pushes further: anti_windup), D acting on the measurement
--     (-kd dx/dt, backward difference; low-passed at d_filter_hz when given), so a
--     reference step gives no derivative kick. Gains are >= 0, per unit of the
--     parameter set's length (1/in, or 1/m for a units = "si" set). Immutable:
--     fields read back (pid.kp, ...); one controller serves any number of runs.
--
--   A Lua controller is a table
--     { rate_hz = 1000, init = function(state) end,
--       update = function(t, meas, state) return ycmd end }
--     state is a fresh table per run, given to init (optional) once before the
--     first sample and to update at every sample; meas = { x, xdot, pcap, prod,
--     pacc, ftotl, ref, err = ref - x } in the parameter set's units. update is
--     called through a protected call: an error in it stops the run and raises
--     from simulate with its traceback and the simulation time.
--
--   controller.lua_pid{ ... }
--     The same PID as a Lua controller, step for step the same arithmetic as the
--     C one: a template for writing your own, and the cross-check of the specs.
--
--   controller.step_info(run, { from, to, t0, band = 0.01, column = "x", tail = 0.5 })
--     Figures of a step response from `from` to `to` starting at t0: rise_time
--     (10 % to 90 % of the move, crossings interpolated; t10, t90), peak, t_peak,
--     overshoot (past `to`, fraction of the move; 0 when it never passes it),
--     settling_time (after t0, to stay within band * |to - from| of `to` until the
--     end; nil if the last sample is outside), ss_error (to - x at the last
--     sample) and tail_error (max |to - x| over the last `tail` seconds).
local core = require("hyd.core")

local M = {}

M.pid = core.pid

function M.lua_pid(opts)
  local c = core.pid(opts)        -- the C constructor checks the options
  local kp, ki, kd = c.kp, c.ki, c.kd
  local lo, hi, aw = c.out_min, c.out_max, c.anti_windup
  local T = 1.0 / c.rate_hz
  local tf = c.d_filter_hz and 1.0 / (2.0 * 3.14159265358979323846 * c.d_filter_hz) or 0.0
  local a = tf / (tf + T)
  return {
    rate_hz = c.rate_hz,
    init = function(s)
      s.integ, s.deriv, s.xprev, s.started = 0.0, 0.0, 0.0, false
    end,
    update = function(_, m, s)
      local e, x = m.ref - m.x, m.x
      local p = kp * e
      local integ, d = s.integ + ki * T * e, 0.0
      if s.started then d = a * s.deriv - kd * (1.0 - a) * (x - s.xprev) / T end
      local v = p + integ + d
      if aw and ((v > hi and e > 0) or (v < lo and e < 0)) then
        integ = s.integ               -- conditional integration
        v = p + integ + d
      end
      s.integ, s.deriv, s.xprev, s.started = integ, d, x, true
      if v < lo then return lo elseif v > hi then return hi end
      return v
    end,
  }
end

local INFO_KEYS = { from = true, to = true, t0 = true, band = true, column = true, tail = true }
M.step_info_options = INFO_KEYS   -- the option names (README documents each)

function M.step_info(run, o)
  if type(o) ~= "table" then error("controller.step_info: expected an options table", 2) end
  require("hyd.options").check(o, INFO_KEYS, "controller.step_info")
  for _, k in ipairs { "from", "to", "t0" } do
    if type(o[k]) ~= "number" then error("controller.step_info: " .. k .. " must be a number", 2) end
  end
  if o.to == o.from then error("controller.step_info: from and to must differ", 2) end
  local band, tail, name = o.band or 0.01, o.tail or 0.5, o.column or "x"
  local t, x = run:get("t"), run:get(name)
  local n, move = #t, o.to - o.from
  local dir = move > 0 and 1 or -1
  local function crossing(frac)     -- first time x passes from + frac * move
    local level = o.from + frac * move
    for i = 2, n do
      if t[i] >= o.t0 and dir * (x[i] - level) >= 0 then
        local a, b = x[i - 1], x[i]
        if b == a or dir * (a - level) >= 0 then return t[i] end
        return t[i - 1] + (t[i] - t[i - 1]) * (level - a) / (b - a)
      end
    end
  end
  local info = { t10 = crossing(0.1), t90 = crossing(0.9) }
  if info.t10 and info.t90 then info.rise_time = info.t90 - info.t10 end
  local ip = 1
  for i = 1, n do if dir * x[i] > dir * x[ip] then ip = i end end
  info.peak, info.t_peak = x[ip], t[ip]
  info.overshoot = math.max(0, dir * (x[ip] - o.to) / math.abs(move))
  local tol = band * math.abs(move)
  if math.abs(x[n] - o.to) <= tol then
    local k = n
    while k > 1 and t[k - 1] >= o.t0 and math.abs(x[k - 1] - o.to) <= tol do k = k - 1 end
    info.settling_time = t[k] - o.t0
  end
  info.ss_error = o.to - x[n]
  info.tail_error = 0
  for i = 1, n do
    if t[i] >= t[n] - tail then info.tail_error = math.max(info.tail_error, math.abs(o.to - x[i])) end
  end
  return info
end

return M
