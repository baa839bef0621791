-- hyd.linear: linear analysis about an operating point, as ACSL's ANALYZE gave
-- the paper its poles: state-space matrices from the C right-hand side's
-- Jacobian, poles (LAPACK), natural frequencies and damping, Bode data, and with
-- paper_assumptions the transfer-function figures of section 2.5 (eqs. 23-29).
local core = require("hyd.core")
local params = require("hyd.params")
local options = require("hyd.options")

local M = {}
local Linear = {}
Linear.__index = Linear

local OUTPUTS = { "x", "xdot", "pcap", "prod" }
local OPTS = { x = true, ycmd = true, direction = true, paper_assumptions = true }

-- Section 2.5's four assumptions, plus zero leakage (eq. 23 has no leakage term).
local function paper_params(p)
  p = params.copy(p)
  p.actuator.coulomb, p.actuator.stick_force, p.actuator.leakage = 0, 0, 0   -- 1.
  p.piping.k_supply, p.piping.k_return, p.piping.k_cap, p.piping.k_rod = 0, 0, 0, 0  -- 2.
  p.valve.deadband, p.valve.lap = 0, nil                                      -- 4. (zero lap)
  return p
end

-- Eqs. (23)-(26) evaluated for system sys at position x (inch-lbf). Areas, mass,
-- Kv and tau are the core's INITIAL values (sys:derived()), never recomputed here.
-- A load spring k and damper c_d to ground (src/model/load.c) add to the
-- hydraulic stiffness and the viscous damping: M s^2 + (C + c_d) s + B (Ac^2/Vc +
-- Ar^2/Vr) + k, so W_N^2 = (B (Ac^2/Vc + Ar^2/Vr) + k) / M.
function M.paper_figures(sys, x)
  local p, d = sys:params(), sys:derived()
  local acap, arod, m, kv = d.acap, d.arod, d.mtotl, d.kqser                  -- kv: eq. (13)
  local vc, vr = acap * x, arod * (p.actuator.length - x)
  local b, c = p.fluid.bulk_modulus, p.actuator.viscous + p.load.damping
  local k = p.load.spring_rate
  local psp = p.supply.pressure
  local wn = math.sqrt((b * (arod ^ 2 / vr + acap ^ 2 / vc) + k) / m)         -- eq. (25) + k
  local flow_gain = kv * math.sqrt(psp / 2)
  local tau = d.tau
  return {
    wn = wn, hz = wn / (2 * math.pi),
    zeta = c / (2 * wn * m),                                                  -- eq. (26)
    flow_gain = flow_gain,                                                    -- Kv sqrt(Psp/2)
    gain = b * flow_gain * (arod / vr + acap / vc) / m,                       -- eq. (23) numerator
    -- eq. (24); with a spring the pressures ramp to hold it back and the steady
    -- velocity is B Kv (Ar/Vr + Ac/Vc) / (B (Ar^2/Vr + Ac^2/Vc) + k)
    velocity_gain = k == 0 and flow_gain * (arod * vc + acap * vr) / (arod ^ 2 * vc + acap ^ 2 * vr)
      or flow_gain * b * (arod / vr + acap / vc) / (b * (arod ^ 2 / vr + acap ^ 2 / vc) + k),
    den = { 1, c / m, wn ^ 2 },                                               -- S^2 + C/M S + W_N^2
    tau = tau, mass = m, vcap = vc, vrod = vr, acap = acap, arod = arod, kv = kv,
  }
end

local function modes_of(poles)
  local modes, real, big = {}, {}, 0
  for _, p in ipairs(poles) do big = math.max(big, math.sqrt(p.re ^ 2 + p.im ^ 2)) end
  for _, p in ipairs(poles) do
    -- an integrator's pole comes out of dgeev as +-1e-18 or so: it is zero
    if math.abs(p.re) <= 1e-12 * big and p.im == 0 then p.re = 0 end
    local mag = math.sqrt(p.re ^ 2 + p.im ^ 2)
    if p.im > 0 then
      modes[#modes + 1] = { wn = mag, hz = mag / (2 * math.pi), zeta = -p.re / mag, re = p.re, im = p.im }
    elseif p.im == 0 then
      real[#real + 1] = { pole = p.re, tau = p.re ~= 0 and -1 / p.re or math.huge }
    end
  end
  table.sort(modes, function(a, b) return a.wn < b.wn end)
  table.sort(real, function(a, b) return a.pole > b.pole end)
  return modes, real
end

-- A system given in SI (units = "si") takes x in metres and answers in SI: the
-- C binding converts (src/lua/l_system.c, with the state table's factors).
local function is_si(sys) return sys:units() == "si" end

-- x as given to sys, in inches (the state table's factor for an SI system).
local X_FACTOR
for _, st in ipairs(core.states) do if st.name == "x" then X_FACTOR = st.si_factor end end
local function X_IN(sys, x) return is_si(sys) and x / X_FACTOR or x end

-- The core's messages speak inches: say what an SI system's caller gave.
function M.si_note(sys, opts, msg)
  if is_si(sys) and type(opts.x) == "number" then
    return msg .. string.format(" (x = %.6g m as given to this SI system)", opts.x)
  end
  return msg
end

-- sys:trim{ x =, ycmd = 0, direction = 1 } for any system, with si_note's words.
function M.trim(c_trim, sys, opts)
  if type(opts) ~= "table" then error("trim: options must be a table, got " .. type(opts), 2) end
  local ok, st = pcall(c_trim, sys, opts)
  if not ok then error(M.si_note(sys, opts, (tostring(st):gsub("^[^:]*:%d+: ", ""))), 2) end
  return st
end

-- sys:linearize{ x = 8.5, ycmd = 0, direction = 1, paper_assumptions = false }
function M.linearize(sys, opts, make_system)
  if type(opts) ~= "table" then error("linearize: options must be a table, got " .. type(opts), 2) end
  options.check(opts, OPTS, "linearize")
  if opts.paper_assumptions ~= nil and type(opts.paper_assumptions) ~= "boolean" then
    error("linearize: paper_assumptions must be a boolean, got " .. type(opts.paper_assumptions), 2)
  end
  if #sys:axes() > 0 then   -- several axes on one supply: lua/hyd/linear_axes.lua
    if opts.paper_assumptions then
      error("linearize: paper_assumptions (section 2.5's one actuator on a constant supply) is "
        .. "for a system without axes", 2)
    end
    local ok, j = pcall(sys._jacobian, sys, { x = opts.x, ycmd = opts.ycmd, direction = opts.direction })
    if not ok then error((tostring(j):gsub("^[^:]*:%d+: ", "")), 2) end
    return setmetatable(require("hyd.linear_axes").linearize(sys, opts, j, modes_of), Linear)
  end
  local target = sys
  if opts.paper_assumptions then
    -- the same parameters (sys:params() is the core's inch-lbf set), in sys's units
    target = make_system(paper_params(sys:params()))
    if is_si(sys) then target = core.system(target:params(), "si") end
  end
  local ok, j = pcall(target._jacobian, target, { x = opts.x, ycmd = opts.ycmd, direction = opts.direction })
  if not ok then error(M.si_note(sys, opts, (tostring(j):gsub("^[^:]*:%d+: ", ""))), 3) end
  -- Constant supply pressure (assumption 3) takes the accumulator out of the model.
  local n = opts.paper_assumptions and 5 or #j.states
  local lin = { states = {}, A = {}, B = {}, C = {}, D = {}, outputs = OUTPUTS, op = j.op,
    paper_assumptions = opts.paper_assumptions and true or false }
  for i = 1, n do
    lin.states[i] = j.states[i]
    lin.A[i] = table.move(j.A[i], 1, n, 1, {})
    lin.B[i] = j.B[i]
  end
  for r, name in ipairs(OUTPUTS) do
    lin.C[r] = {}
    for i = 1, n do lin.C[r][i] = lin.states[i] == name and 1 or 0 end
    lin.D[r] = 0
  end
  lin.poles = core.eig(lin.A)
  lin.modes, lin.real_poles = modes_of(lin.poles)
  -- xdot per unit command at low frequency (x itself integrates)
  local g = core.freqresp(lin.A, lin.B, lin.C, { 1e-9 })[1][2]
  lin.velocity_gain = math.sqrt(g[1] ^ 2 + g[2] ^ 2)
  -- eqs. (23)-(26) in the paper's inch-lbf units whatever the system's (wn, zeta and
  -- tau have no length in them)
  if opts.paper_assumptions then lin.paper = M.paper_figures(target, X_IN(sys, opts.x)) end
  lin.units = sys:units()
  return setmetatable(lin, Linear)
end

local function unwrap(deg)
  for i = 2, #deg do
    while deg[i] - deg[i - 1] > 180 do deg[i] = deg[i] - 360 end
    while deg[i] - deg[i - 1] < -180 do deg[i] = deg[i] + 360 end
  end
  return deg
end

-- lin:bode(freqs_hz [, axis]) -> { f_hz = {...}, x = { mag_db = {...}, phase_deg = {...} }, ... }
-- A system with axes has one input per axis: axis names it (default the first),
-- and the outputs are every axis's ("aileron.x", ...).
function Linear:bode(freqs, axis)
  if type(freqs) ~= "table" or #freqs == 0 then error("bode: expected an array of frequencies in Hz", 2) end
  local w = {}
  for i, f in ipairs(freqs) do
    if type(f) ~= "number" or not (f > 0) or f == math.huge then -- luacheck: ignore 581 (NaN too)
      error(string.format("bode: frequency %d = %s: expected a finite number > 0 (Hz)", i, tostring(f)), 2)
    end
    if i > 1 and f <= freqs[i - 1] then error("bode: frequencies must increase", 2) end
    w[i] = 2 * math.pi * f
  end
  local B = self.B
  if self.axes then B = require("hyd.linear_axes").input_column(self, axis) end
  local resp = core.freqresp(self.A, B, self.C, w)
  local out = { f_hz = table.move(freqs, 1, #freqs, 1, {}) }
  for r, name in ipairs(self.outputs) do
    local mag, ph = {}, {}
    for i = 1, #w do
      local g = resp[i][r]
      mag[i] = 20 * math.log(math.sqrt(g[1] ^ 2 + g[2] ^ 2), 10)
      ph[i] = math.deg(math.atan(g[2], g[1]))
    end
    out[name] = { mag_db = mag, phase_deg = unwrap(ph) }
  end
  return out
end

-- Logarithmically spaced frequencies, n per decade, from f0 to f1 Hz.
function M.logspace(f0, f1, per_decade)
  local f, n = {}, math.floor(math.log(f1 / f0, 10) * per_decade + 0.5)
  for i = 0, n do f[#f + 1] = f0 * 10 ^ (i / per_decade) end
  return f
end

-- Writes a Bode table as CSV through the one writer: true, or nil, "path: reason".
function M.write_bode_csv(bode, path, outputs)
  outputs = outputs or OUTPUTS
  local head = { "f [Hz]" }
  for _, o in ipairs(outputs) do
    head[#head + 1] = o .. "_mag [dB]"
    head[#head + 1] = o .. "_phase [deg]"
  end
  local lines = { table.concat(head, ",") }
  for i, fr in ipairs(bode.f_hz) do
    local row = { core.fmt(fr) }
    for _, o in ipairs(outputs) do
      row[#row + 1] = core.fmt(bode[o].mag_db[i])
      row[#row + 1] = core.fmt(bode[o].phase_deg[i])
    end
    lines[#lines + 1] = table.concat(row, ",")
  end
  lines[#lines + 1] = ""
  return core.write_file(path, table.concat(lines, "\n"), "write_bode_csv")
end

-- A Bode table seen as a run (columns, get, unit), so hyd.plot can draw it.
function M.bode_run(bode, outputs)
  local cols, data, units = { "f_hz" }, { f_hz = bode.f_hz }, { f_hz = "Hz" }
  for _, o in ipairs(outputs or OUTPUTS) do
    if not bode[o] then error("bode_run: no output '" .. tostring(o) .. "' in the Bode table", 2) end
    cols[#cols + 1], data[o .. "_mag"], units[o .. "_mag"] = o .. "_mag", bode[o].mag_db, "dB"
    cols[#cols + 1], data[o .. "_phase"], units[o .. "_phase"] = o .. "_phase", bode[o].phase_deg, "deg"
  end
  return {
    columns = function() return cols end,
    get = function(_, name) return data[name] end,
    unit = function(_, name) return units[name] end,
  }
end

-- lin:bode_freqs([f0, f1, per_decade]) -> increasing frequencies in Hz: a log grid
-- (default 0.1-100 Hz, 40 per decade) plus, around each oscillatory mode in the range
-- (a pole pair with natural frequency fn, damping zeta), 41 points across
-- fn (1 +- 3 zeta) (its half-power band is fn (1 +- zeta)), so the resonance peak is
-- resolved however lightly damped it is.
function Linear:bode_freqs(f0, f1, per_decade)
  f0, f1 = f0 or 0.1, f1 or 100
  local f = M.logspace(f0, f1, per_decade or 40)
  for _, p in ipairs(self.poles) do
    local wn = math.sqrt(p.re ^ 2 + p.im ^ 2)
    local fn, zeta = wn / (2 * math.pi), wn > 0 and -p.re / wn or 1
    if p.im > 0 and zeta > 0 and zeta < 0.5 and fn >= f0 and fn <= f1 then
      for k = -20, 20 do
        local v = fn * (1 + 3 * zeta * k / 20)
        if v >= f0 and v <= f1 then f[#f + 1] = v end
      end
    end
  end
  table.sort(f)
  local out = {}
  for _, v in ipairs(f) do
    if #out == 0 or v > out[#out] * (1 + 1e-9) then out[#out + 1] = v end
  end
  return out
end

-- lin:plot_bode(path [, { freqs = {...}, outputs = {"x", ...}, title = ... }]):
-- for each output per unit command, two stacked panels sharing a log frequency axis:
-- magnitude in dB over phase in degrees (gnuplot; returns the path, or nil and a
-- message as hyd.plot does). freqs default to lin:bode_freqs().
function Linear:plot_bode(path, opts)
  opts = opts or {}
  options.check(opts, { "freqs", "outputs", "title" }, "plot_bode")
  local outputs = opts.outputs or { "x" }
  local freqs = opts.freqs or self:bode_freqs()
  local panels = {}
  for _, o in ipairs(outputs) do
    panels[#panels + 1] = { title = o .. " / ycmd: magnitude", left = { o .. "_mag" },
      left_label = "magnitude [dB]" }
    panels[#panels + 1] = { title = o .. " / ycmd: phase", left = { o .. "_phase" },
      left_label = "phase [deg]" }
  end
  local title = opts.title or string.format("Bode plot at x = %g in%s", self.op.x,
    self.paper_assumptions and " (paper's assumptions)" or "")
  local layout = { title = title, x = "f_hz", x_label = "f [Hz]", logx = true, panels = panels }
  return require("hyd.plot").run(M.bode_run(self:bode(freqs), outputs), path, layout,
    { height = 60 + 280 * #panels })
end

M.Linear = Linear
return M
