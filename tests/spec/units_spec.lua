-- units_spec.lua: hyd.units: the conversions and their exact factors, parameter
-- sets in SI (every schema unit has an SI form; the preset converts both ways
-- exactly), and the paper's preset in SI reproducing the inch-pound runs, open
-- and closed loop, column by column after conversion.
local hyd = require "hyd"
local U = hyd.units
local S = hyd.signal

local function raises(fragment, f, ...)
  local ok, err = pcall(f, ...)
  assert.is_false(ok, "expected an error matching " .. fragment)
  assert.truthy(tostring(err):find(fragment, 1, true), tostring(err))
end

describe("hyd.units conversions", function()
  it("uses the exact definitions", function()
    assert.are.equal(0.0254, U.convert(1, "in", "m"))
    assert.is.rel_near(25.4, U.convert(1, "in", "mm"), 1e-15)
    assert.is.rel_near(1, U.convert(25.4, "mm", "in"), 1e-15)
    assert.are.equal(4.4482216152605, U.convert(1, "lbf", "N"))
    assert.are.equal(0.45359237, U.convert(1, "lbm", "kg"))
    assert.is.rel_near(6894.757293168361, U.convert(1, "psi", "Pa"), 1e-15)
    assert.is.rel_near(0.06894757293168361, U.convert(1, "psi", "bar"), 1e-15)
    assert.is.rel_near(6.894757293168361e-3, U.convert(1, "psi", "MPa"), 1e-15)
    assert.is.rel_near(3.785411784, U.convert(1, "gal", "L"), 1e-15)
    assert.is.rel_near(0.016387064, U.convert(1, "in3", "L"), 1e-15)
    assert.is.rel_near(231, U.convert(1, "gal", "in3"), 1e-15)
    assert.is.rel_near(3.785411784, U.convert(1, "gpm", "L/min"), 1e-15)
    assert.is.rel_near(60 / 231, U.convert(1, "in3/s", "gpm"), 1e-15)
    assert.is.rel_near(0.016387064 * 60, U.convert(1, "in3/s", "L/min"), 1e-15)
    assert.are.equal(U.convert(2, "in^3/s", "m^3/s"), U.convert(2, "in3/s", "m3/s"))
  end)

  it("converts there and back, and agrees with factor, to_si and from_si", function()
    for _, c in ipairs { { 3000, "psi", "MPa" }, { 8.5, "in", "m" }, { 14.5, "gpm", "L/min" },
                         { 2050, "lbm", "kg" }, { 75, "lbf", "N" }, { 5, "gal", "L" } } do
      local v, a, b = c[1], c[2], c[3]
      assert.is.rel_near(v, U.convert(U.convert(v, a, b), b, a), 2e-16 * 4)
      assert.is.rel_near(U.convert(v, a, b), v * U.factor(a, b), 1e-15)
      assert.is.rel_near(v, U.from_si(U.to_si(v, a), a), 1e-15)
    end
    assert.are.equal("pressure", U.dimension("psig"))
    assert.is_nil(U.dimension("furlong"))
  end)

  it("refuses unknown units and mixed dimensions", function()
    raises("unknown unit \"furlong\"", U.convert, 1, "furlong", "m")
    raises("cannot convert psi (pressure) to m (length)", U.convert, 1, "psi", "m")
    raises("value must be a number", U.convert, "1", "in", "m")
    raises("cannot convert", U.factor, "gal", "gpm")
  end)

  it("still gives each output column's inch-lbf unit", function()
    assert.are.equal("in", U.x)
    assert.are.equal("gpm", U.qcapg)
    assert.are.equal("psig", U.columns.pcap)
  end)

  it("has the same factors as the C side (run columns)", function()
    local c = U.constants
    assert.are.equal(c.pa_per_psi, 4.4482216152605 / (0.0254 * 0.0254))
    assert.are.equal(c.m3_per_in3, 0.0254 * 0.0254 * 0.0254)
  end)
end)

describe("parameter sets in SI", function()
  it("has an SI unit for every unit of the schema", function()
    for _, row in ipairs(hyd.params.schema) do
      assert.is_truthy(U.param_units[row[3]], "no SI form for " .. row[3] .. " of " .. row[1] .. "." .. row[2])
      assert.is_string(U.param_unit(row[1], row[2], "si"))
    end
    assert.are.equal("m", U.param_unit("actuator", "bore", "si"))
    assert.are.equal("in", U.param_unit("actuator", "bore"))
    assert.are.equal("Pa (gauge)", U.param_unit("supply", "pressure", "si"))
    assert.are.equal("m^3/s", U.param_unit("valve", "rated_flow", "si"))
  end)

  for _, variant in ipairs { "table1", "listing" } do
    it("gives the " .. variant .. " preset in SI, which converts back exactly", function()
      local ip = hyd.presets.tm101644{ variant = variant }
      local si = hyd.presets.tm101644{ variant = variant, units = "si" }
      assert.are.equal("si", si.units)
      assert.are.equal(variant, si.variant)
      assert.are.equal(0.0508, si.actuator.bore)
      assert.is.rel_near(3000 * 6894.757293168361, si.supply.pressure, 1e-15)
      assert.is.rel_near(5 * 3.785411784e-3, si.accumulator.volume, 1e-15)
      assert.is.rel_near(40 * 3.785411784e-3 / 60, si.valve.rated_flow, 1e-15)
      assert.is.rel_near(2000 * 4.4482216152605, si.actuator.weight_load, 1e-15)
      assert.are.equal(0.02, si.valve.deadband)
      assert.are.equal(ip.valve.bandwidth_hz, si.valve.bandwidth_hz)
      assert.are.equal(231, si.constants.in3_per_gal)
      assert.are.same(ip, U.params_from_si(si))      -- bit for bit: the same core run
    end)
  end

  it("refuses unknown unit systems and double conversions", function()
    raises("units = cgs", hyd.presets.tm101644, { units = "cgs" })
    local p = hyd.presets.tm101644()
    p.units = "imperial"
    raises("units = \"imperial\": expected \"si\" or \"in-lbf\"", hyd.system, p)
    raises("already in si", U.params_to_si, hyd.presets.tm101644{ units = "si" })
    raises("expected a set with units = \"si\"", U.params_from_si, hyd.presets.tm101644())
  end)

  it("validates an SI set, naming the field with its SI value", function()
    local p = hyd.presets.tm101644{ units = "si" }
    p.actuator.rod = 0.06
    raises("in SI: actuator.rod = 0.06 m", hyd.system, p)
    p = hyd.presets.tm101644{ units = "si" }
    p.valve.bandwith_hz = 25
    raises("did you mean valve.bandwidth_hz?", hyd.system, p)
    p = hyd.presets.tm101644()
    p.units = "in-lbf"
    assert.are.equal("in-lbf", hyd.system(p):units())
  end)
end)

-- Each column of the SI run against the inch-pound one converted (its factor from
-- hyd.units), within 1e-6 of the column's peak magnitude (samples cross zero, so
-- a per-sample relative error means nothing there). The core integrates the same
-- numbers (the preset converts back exactly), so the runs agree to rounding.
local FACTOR = {
  x = { "in", "m" }, xdot = { "in", "m" }, xddot = { "in", "m" },
  pcap = { "psi", "Pa" }, prod = { "psi", "Pa" }, pacc = { "psi", "Pa" }, pnode = { "psi", "Pa" },
  psrvp = { "psi", "Pa" }, psrvt = { "psi", "Pa" }, psrva = { "psi", "Pa" }, psrvb = { "psi", "Pa" },
  qpump = { "in3/s", "m3/s" }, qrelief = { "in3/s", "m3/s" },
  qcap = { "in3/s", "m3/s" }, qrod = { "in3/s", "m3/s" }, qsup = { "in3/s", "m3/s" },
  qret = { "in3/s", "m3/s" }, ql = { "in3/s", "m3/s" }, delvol = { "in3", "m3" },
  ftotl = { "lbf", "N" }, fcf = { "lbf", "N" },
}

local function compare(a, b, names)
  local worst = 0
  for _, name in ipairs(names) do
    local f = FACTOR[name] and U.factor(FACTOR[name][1], FACTOR[name][2]) or 1
    local A, B = a:get(name), b:get(name)
    assert.are.equal(#A, #B)
    local peak = 0
    for i = 1, #A do peak = math.max(peak, math.abs(A[i] * f)) end
    local bad
    for i = 1, #A do
      local d = math.abs(A[i] * f - B[i])
      if not bad and not (d <= 1e-6 * peak) then bad = i end -- luacheck: ignore 581 (NaN too)
      if peak > 0 then worst = math.max(worst, d / peak) end
    end
    assert.is_nil(bad, bad and ("%s at t = %g: %.17g vs %.17g"):format(name, a:get("t")[bad],
      A[bad] * f, B[bad]))
  end
  return worst
end

describe("the paper's preset in SI", function()
  for _, variant in ipairs { "table1", "listing" } do
    for _, case in ipairs(hyd.presets.tm101644_cases()) do
      it(("reproduces %s (%s) after conversion"):format(case.name, variant), function()
        local ip = hyd.system(hyd.presets.tm101644{ variant = variant })
        local si = hyd.system(hyd.presets.tm101644{ variant = variant, units = "si" })
        assert.are.equal("si", si:units())
        local a = ip:simulate{ command = case.command, t_end = case.t_end, output_dt = 1e-3 }
        local b = si:simulate{ command = case.command, t_end = case.t_end, output_dt = 1e-3 }
        assert.are.equal("si", b.units)
        assert.are.equal(a.stats.events, b.stats.events)
        compare(a, b, a:columns())
        -- the *g flows stay in gal/min, with the same flows in L/min beside them
        for _, q in ipairs { "qcap", "qrod", "qsup", "qret" } do
          local G, L, Q = b:get(q .. "g"), b:get(q .. "_lpm"), a:get(q)
          for i = 1, #G, 50 do
            assert.is.near(U.convert(G[i], "gpm", "L/min"), L[i], 1e-9 * (1 + math.abs(L[i])))
            assert.is.near(U.convert(Q[i], "in3/s", "L/min"), L[i], 1e-12 * (1 + math.abs(L[i])))
          end
        end
      end)
    end
  end

  it("names the SI units in the columns and the CSV header", function()
    local r = hyd.system(hyd.presets.tm101644{ units = "si" }):simulate{ command = 0.3, t_end = 0.05 }
    local want = { t = "s", x = "m", xdot = "m/s", xddot = "m/s^2", xg = "g", pcap = "Pa", pacc = "Pa",
      qcap = "m^3/s", qcapg = "gpm", qcap_lpm = "L/min", ql = "m^3/s", delvol = "m^3",
      ftotl = "N", fcf = "N", ycmd = "-", stuck = "-" }
    for name, unit in pairs(want) do assert.are.equal(unit, r:unit(name), name) end
    local cols = table.concat(r:columns(), " ")
    assert.truthy(cols:find("qretg qcap_lpm qrod_lpm qsup_lpm qret_lpm ql", 1, true))
    local path = os.tmpname()
    r:write_csv(path)
    local f = assert(io.open(path))
    local header = f:read("l")
    f:close()
    os.remove(path)
    assert.truthy(header:find("x [m],xdot [m/s]", 1, true))
    assert.truthy(header:find("qcapg [gpm]", 1, true))
    assert.truthy(header:find("qcap_lpm [L/min]", 1, true))
    local ip = hyd.system(hyd.presets.tm101644()):simulate{ command = 0.3, t_end = 0.05 }
    local always = {}   -- in-lbf runs are unchanged: the columns every run has
    for _, c in ipairs(hyd.column_table) do if c.when == "always" then always[#always + 1] = c.name end end
    assert.are.same(always, ip:columns())
    assert.are.equal("in", ip:unit("x"))
  end)

  it("closes the loop in SI: reference in m, gains per m, the same trace", function()
    local IN = U.convert(1, "in", "m")
    local ip = hyd.system(hyd.presets.tm101644())
    local si = hyd.system(hyd.presets.tm101644{ units = "si" })
    local a = ip:simulate{ reference = 0.5 + 8 * S.step(0.1), t_end = 1,
      controller = hyd.controller.pid{ kp = 0.45, ki = 0.6, kd = 0.001 } }
    local b = si:simulate{ reference = 0.5 * IN + 8 * IN * S.step(0.1), t_end = 1,
      controller = hyd.controller.pid{ kp = 0.45 / IN, ki = 0.6 / IN, kd = 0.001 / IN } }
    assert.are.equal("m", b:unit("ref"))
    compare(a, b, { "x", "xdot", "pcap", "prod", "qcap", "qrod", "u" })
    -- a Lua controller sees SI measurements
    local seen
    si:simulate{ reference = 0.2, t_end = 0.002, controller = { update = function(t, m)
      if t == 0 then seen = m end
      return 0
    end } }
    assert.are.equal(0.5 * IN, seen.x)
    assert.is.rel_near(a:at(0, "pcap") * U.factor("psi", "Pa"), seen.pcap, 1e-12)
    assert.is.rel_near(a:at(0, "ftotl") * U.factor("lbf", "N") + 1, seen.ftotl + 1, 1e-12)
  end)
end)
