-- line_spec.lua: segmented lines, piping.<line> = { length, diameter, segments }
-- (src/model/line.c, docs/MODEL.md section 13).
--
-- Expected values come from the equations, not from runs:
--   a line blocked at the valve and fed at constant pressure is a fixed-free
--   chain of N inertances I = rho Ls / A and capacitances C = A Ls / B (half of
--   one at the blocked end), Ls = L/N; its lowest mode is
--     w1 = 2 sin(pi/(4N)) / sqrt(I C) = (2N c / L) sin(pi/(4N)),  c = sqrt(B/rho),
--   which tends to the quarter-wave resonance c/(4L) (in Hz) as N grows, the
--   error falling as 1/N^2; each mode's damping is the laminar R/I over 2 w:
--   zeta = 16 nu / (D^2 w);
--   at steady turbulent flow the line drops f (L/D) rho v^2 / 2, Blasius'
--   f = 0.3164 Re^-1/4, Re = v D / nu.
local hyd = require "hyd"
local S = hyd.signal
local helpers = require "helpers"

local L, D = 240.0, 0.5            -- a 20 ft, 1/2 in supply line

local function ideal_with_line(n, edit)
  local p = hyd.presets.tm101644()
  p.supply.kind = "ideal"          -- a constant pressure at the line's far end
  if n then p.piping.supply = { length = L, diameter = D, segments = n } end
  if edit then edit(p) end
  return p
end

-- The modes of the linearised line: those the system without it does not have
-- (the valve is shut at ycmd = 0, so the line's block is decoupled).
local function line_modes(n)
  local base = hyd.system(ideal_with_line(nil)):linearize{ x = 8.5 }
  local lin = hyd.system(ideal_with_line(n)):linearize{ x = 8.5 }
  local out = {}
  for _, m in ipairs(lin.modes) do
    local known = false
    for _, b in ipairs(base.modes) do
      if math.abs(b.wn - m.wn) <= 1e-9 * b.wn then known = true end
    end
    if not known then out[#out + 1] = m end
  end
  table.sort(out, function(a, b) return a.wn < b.wn end)
  return out, lin
end

describe("a segmented line", function()
  local p0 = hyd.presets.tm101644()
  local c = math.sqrt(p0.fluid.bulk_modulus / p0.fluid.density)
  local f_qw = c / (4 * L)

  it("has a quarter-wave resonance that converges to c/(4L) as N grows", function()
    local rows, errs = {}, {}
    rows[1] = string.format("line_spec: quarter-wave resonance of a %g in line, c/(4L) = %.6f Hz", L, f_qw)
    rows[2] = "     N   f1 (Hz)       error        chain formula"
    for _, n in ipairs { 1, 2, 4, 8, 16 } do
      local modes = line_modes(n)
      assert.are.equal(n, #modes)                   -- one mode per segment
      local f1 = modes[1].hz
      local chain = (4 * n / math.pi) * math.sin(math.pi / (4 * n)) * f_qw
      local err = math.abs(f1 - f_qw) / f_qw
      rows[#rows + 1] = string.format("  %4d   %.6f   %.3e   %.6f", n, f1, err, chain)
      assert.is.near(chain, f1, 1e-8 * chain)       -- the chain the docs describe
      local nu, w = p0.fluid.viscosity, 2 * math.pi * f1
      assert.is.near(16 * nu / (D * D * w), modes[1].zeta, 1e-6 * modes[1].zeta)
      if #errs > 0 then assert.is_true(err < errs[#errs] / 3, "error shrinks with N") end
      errs[#errs + 1] = err
    end
    print(table.concat(rows, "\n"))
    assert.is_true(errs[#errs] < 1e-3, "within 0.1 % at N = 16")
  end)

  it("adds 2N states named after the line; the paper's set keeps six", function()
    local _, lin = line_modes(3)
    assert.are.same({ "yv", "x", "xdot", "pcap", "prod", "delvol", "supply_p1", "supply_q1",
      "supply_p2", "supply_q2", "supply_p3", "supply_q3" }, lin.states)
    assert.are.equal(6, #hyd.system(hyd.presets.tm101644()):linearize{ x = 8.5 }.states)
    local st = hyd.system(ideal_with_line(3)):trim{ x = 8.5 }
    assert.are.equal(p0.supply.pressure, st.supply_p3)
    assert.are.equal(0, st.supply_q2)
  end)

  it("drops f (L/D) rho v^2/2 at steady turbulent flow (Blasius)", function()
    local p = ideal_with_line(4)
    local run = hyd.system(p):simulate{ command = 0.3 * S.step(0.05), t_end = 0.6, output_dt = 1e-3 }
    assert.are.equal("ok", run.status)
    local q = run:at(0.55, "qsup")
    local v = q / (math.pi / 4 * D * D)
    local re = v * D / p.fluid.viscosity
    assert.is_true(re > 4000)
    local want = 0.3164 * re ^ -0.25 * (L / D) * p.fluid.density * v * v / 2
    local got = run:at(0.55, "pacc") - run:at(0.55, "psrvp")
    print(string.format("line_spec: steady drop %.4f psi at Re = %.0f, Blasius %.4f", got, re, want))
    -- the water hammer of the opening has rung down to a few tenths of a percent
    assert.is.near(want, got, 5e-3 * want)
    -- the source delivers what the valve passes: the line holds no more oil
    assert.is.near(run:at(0.55, "qcap"), q, 1e-3 * q)
  end)

  it("runs the paper's other lines as segments, with BDF, Adams and RK4 alike", function()
    local p = hyd.presets.tm101644()
    p.piping["return"] = { length = 120, diameter = 0.5, segments = 2 }
    p.piping.cap = { length = 24, diameter = 0.5, segments = 2 }
    p.piping.rod = { length = 24, diameter = 0.5, segments = 2 }
    local cmd = 0.3 * (S.step(0.2) - S.step(0.7))
    local x = {}
    for _, solver in ipairs { { method = "bdf" }, { method = "adams" }, { method = "rk4", dt = 2e-5 } } do
      local run = hyd.system(p):simulate{ command = cmd, t_end = 1.0, output_dt = 1e-3, solver = solver }
      assert.are.equal("ok", run.status)
      x[#x + 1] = run:at(1.0, "x")
    end
    assert.is.near(x[1], x[2], 1e-3)
    assert.is.near(x[1], x[3], 1e-3)
  end)

  it("gives sys:sensitivity the line's coefficients (d(x)/d(diameter) against central FD)", function()
    local p = hyd.presets.tm101644()
    p.piping.supply = { length = L, diameter = D, segments = 2 }
    local cmd = 0.3 * (S.step(0.2) - S.step(0.7))
    local r = hyd.system(p):sensitivity{ command = cmd, params = { "piping.supply.diameter" },
      columns = { "x" }, t_end = 0.4, output_dt = 1e-3 }
    assert.are.equal("ok", r.status)
    local h, x = 1e-4 * D, {}
    for i, d in ipairs { D + h, D - h } do
      local q = hyd.merge(p, { ["piping.supply.diameter"] = d })
      x[i] = hyd.system(q):simulate{ command = cmd, t_end = 0.4, output_dt = 1e-3,
        solver = { rtol = 1e-9 } }:at(0.4, "x")
    end
    local fd = (x[1] - x[2]) / (2 * h)
    assert.is.near(fd, r:at(0.4, "d(x)/d(piping.supply.diameter)"), 1e-4 * math.abs(fd))
    local sys = hyd.system(p)
    helpers.raises("not a continuous parameter", sys.sensitivity, sys,
      { command = cmd, params = { "piping.supply.segments" }, t_end = 0.1 })
    helpers.raises("belongs to a sub-table the set does not give", sys.sensitivity, sys,
      { command = cmd, params = { "piping.cap.length" }, t_end = 0.1 })
  end)

  it("refuses a bad line by name", function()
    local function refused(line, text)
      local p = hyd.presets.tm101644()
      p.piping.cap = line
      helpers.raises(text, hyd.system, p)
    end
    refused({ length = 24, diameter = 0, segments = 2 }, "piping.cap.diameter = 0: expected a finite number > 0")
    refused({ length = -1, diameter = 0.5, segments = 2 }, "piping.cap.length = -1: expected a finite number > 0")
    refused({ length = 24, diameter = 0.5, segments = 0 }, "piping.cap.segments = 0: expected an integer in [1, 16]")
    refused({ length = 24, diameter = 0.5, segments = 17 }, "piping.cap.segments = 17: expected an integer in [1, 16]")
    refused({ length = 24, diameter = 0.5, segments = 2.5 }, "piping.cap.segments = 2.5: expected an integer")
    refused({ length = 24, diameter = 0.5 }, "missing parameter piping.cap.segments")
    refused({ length = 24, diameter = 0.5, segments = 2, diam = 1 }, "unknown parameter piping.cap.diam")
    refused(0.5, "piping.cap = 0.5: expected a table { diameter, length, segments }")
    local p = hyd.presets.tm101644()
    p.fluid.density = 0
    helpers.raises("fluid.density = 0: expected a finite number > 0", hyd.system, p)
  end)

  it("round-trips through hyd.merge, SI, core_params and parameter files", function()
    local p = hyd.merge(ideal_with_line(4), { ["piping.supply.segments"] = 8 })
    assert.are.same({ length = L, diameter = D, segments = 8 }, p.piping.supply)
    p = hyd.merge(p, { piping = { supply = { diameter = 0.75 } } })
    assert.are.same({ length = L, diameter = 0.75, segments = 8 }, p.piping.supply)
    local si = hyd.units.params_to_si(p)
    assert.are.equal(L * 0.0254, si.piping.supply.length)
    assert.are.same(hyd.system(p):core_params(), hyd.system(si):core_params())
    assert.are.same(p.piping.supply, hyd.system(p):core_params().piping.supply)
    assert.is_nil(hyd.system(hyd.presets.tm101644()):core_params().piping.supply)
    p.piping["return"] = { length = 60, diameter = 0.625, segments = 1 }
    local path = helpers.tmpdir() .. "/line.lua"
    assert(hyd.params.save(p, path))
    assert.are.same(p, hyd.params.load(path))
    assert.are.same(p, dofile(path))                 -- a Lua table literal ("return" quoted)
  end)
end)
