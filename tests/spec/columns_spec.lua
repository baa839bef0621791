-- columns_spec.lua: the one table of output columns and the one of states
-- (src/model/columns.c, states.c) as Lua sees them: hyd.columns lists every column
-- a run can have, run:columns() is exactly the table's rows for the run's kind (in
-- order, with the table's units, in CSV headers too), an SI run shows each stored
-- value times the table's factor, and solver.atol, trim and linearize use the
-- state names of the table.
local hyd = require "hyd"
local S = hyd.signal
local helpers = require "helpers"

local function rows_for(si, closed)
  local names, units = {}, {}
  for _, c in ipairs(hyd.column_table) do
    if c.when == "always" or (c.when == "si" and si) or (c.when == "closed_loop" and closed) then
      names[#names + 1] = c.name
      units[#units + 1] = si and c.si_unit or c.unit
    end
  end
  return names, units
end

local function run_of(si, closed)
  local sys = hyd.system(hyd.presets.tm101644(si and { units = "si" } or nil))
  local IN = si and 0.0254 or 1
  if closed then
    return sys:simulate{ reference = IN * (0.5 + 2 * S.step(0.01)), t_end = 0.05,
      controller = hyd.controller.pid{ kp = 0.45 / IN } }
  end
  return sys:simulate{ command = 0.3 * S.step(0.01), t_end = 0.05 }
end

describe("the column table", function()
  it("is hyd.columns, in the order runs show them, with units and meanings", function()
    assert.are.equal(#hyd.column_table, #hyd.columns)
    for k, c in ipairs(hyd.column_table) do
      assert.are.equal(c.name, hyd.columns[k])
      assert.are.equal(c.unit, hyd.units[c.name])           -- hyd.units.<column>, as before
      assert.truthy(c.si_factor > 0 and #c.meaning > 0, c.name)
      assert.truthy(c.when == "always" or c.when == "si" or c.when == "closed_loop" or c.when == "rotary"
        or c.when == "lines")
    end
    assert.are.same(hyd.core.si_factors.m_per_in, hyd.units.constants.m_per_in)
    assert.are.same(hyd.core.si_factors.pa_per_psi, hyd.units.constants.pa_per_psi)
    assert.are.equal("in", hyd.units.column_unit("x"))
    local u, f = hyd.units.column_unit("x", "si")
    assert.are.equal("m", u)
    assert.are.equal(0.0254, f)
  end)

  for _, kind in ipairs { { false, false }, { true, false }, { false, true }, { true, true } } do
    local si, closed = kind[1], kind[2]
    it(string.format("gives the columns of a run (%s, %s)", si and "SI" or "in-lbf",
        closed and "closed loop" or "open loop"), function()
      local r = run_of(si, closed)
      local names, units = rows_for(si, closed)
      assert.are.same(names, r:columns())
      local head = {}
      for k, n in ipairs(names) do
        assert.are.equal(units[k], r:unit(n))
        head[k] = string.format("%s [%s]", n, units[k])
      end
      local path = helpers.tmpdir() .. "/run.csv"
      r:write_csv(path)
      assert.are.equal(table.concat(head, ","), helpers.read(path):match("^[^\n]*"))
      -- how many: 35, 39 in SI, 37 closed loop, 41 both
      assert.are.equal(35 + (si and 4 or 0) + (closed and 2 or 0), #r:columns())
    end)
  end

  it("converts an SI run's columns with the table's factors, exactly", function()
    local ip, si = run_of(false, false), run_of(true, false)
    for _, c in ipairs(hyd.column_table) do
      if c.when == "always" then
        local a, b = ip:get(c.name), si:get(c.name)
        for i = 1, #a, 7 do assert.are.equal(a[i] * c.si_factor, b[i]) end
      end
    end
    local a, b = ip:get("qsup"), si:get("qsup_lpm")
    assert.is.rel_near(a[30] * 0.016387064 * 60, b[30], 1e-15)
  end)

  it("takes an SI reference in metres into the core's inches and shows it back in metres", function()
    local ip = hyd.system(hyd.presets.tm101644())
    local si = hyd.system(hyd.presets.tm101644{ units = "si" })
    local pid_in, pid_si = hyd.controller.pid{ kp = 0.45 }, hyd.controller.pid{ kp = 0.45 / 0.0254 }
    for _, ref in ipairs { { 0.5 + 2 * S.step(0.01), 0.0254 * 0.5 + 0.0254 * 2 * S.step(0.01) },
                           { function(t) return 0.5 + 40 * t end, function(t) return 0.0254 * (0.5 + 40 * t) end } } do
      local a = ip:simulate{ reference = ref[1], controller = pid_in, t_end = 0.05 }
      local b = si:simulate{ reference = ref[2], controller = pid_si, t_end = 0.05 }
      local ra, rb, xa, xb = a:get("ref"), b:get("ref"), a:get("x"), b:get("x")
      for i = 1, #ra, 5 do
        assert.is.rel_near(ra[i] * 0.0254, rb[i], 1e-15)
        assert.is.rel_near(xa[i] * 0.0254, xb[i], 1e-12)
      end
      assert.are.equal("m", b:unit("ref"))
    end
  end)

  it("refuses a column the run does not have, naming it", function()
    local r = run_of(false, false)
    local ok, err = pcall(r.get, r, "qcap_lpm")
    assert.is_false(ok)
    assert.truthy(tostring(err):find("unknown column 'qcap_lpm' (it appears only in SI runs", 1, true), err)
    ok, err = pcall(r.unit, r, "u")
    assert.is_false(ok)
    assert.truthy(tostring(err):find("unknown column 'u' (it appears only in closed-loop runs", 1, true), err)
    ok, err = pcall(r.get, r, "nope")
    assert.is_false(ok)
    assert.truthy(tostring(err):find("unknown column 'nope' (see run:columns())", 1, true), err)
  end)
end)

describe("the state table", function()
  it("names solver.atol's keys, trim's and linearize's states", function()
    local names = {}
    for k, s in ipairs(hyd.states) do
      names[k] = s.name
      assert.truthy(s.scale > 0 and s.si_factor > 0 and #s.meaning > 0, s.name)
    end
    assert.are.same({ "yv", "x", "xdot", "pcap", "prod", "delvol", "yvdot", "pnode", "pdisp" },
      { table.unpack(names, 1, 9) })
    -- then each line that may be segmented (line_spec), as many segments as its
    -- schema row allows: <line>_p<j>, <line>_q<j>
    local lines, nseg = {}, nil
    for _, row in ipairs(hyd.params.schema) do
      local line = row.path:match("^piping%.(%w+)%.segments$")
      if line then
        lines[#lines + 1] = line
        nseg = tonumber(row.rule_text:match("%[1, (%d+)%]"))
      end
    end
    assert.truthy(#lines > 0 and nseg and nseg > 1)
    assert.are.equal(9 + #lines * 2 * nseg, #names)
    local first = lines[1]
    assert.are.same({ first .. "_p1", first .. "_q1", first .. "_p2" }, { table.unpack(names, 10, 12) })
    assert.are.equal(lines[#lines] .. "_q" .. nseg, names[#names])
    local sys = hyd.system(hyd.presets.tm101644())
    local atol = {}
    for _, s in ipairs(hyd.states) do atol[s.name] = 1e-6 * s.scale end
    assert.are.equal("ok", sys:simulate{ command = 0.1, t_end = 0.01, solver = { atol = atol } }.status)
    local ok, err = pcall(sys.simulate, sys, { command = 0.1, t_end = 0.01, solver = { atol = { ycmd = 1 } } })
    assert.is_false(ok)
    -- the nearest few of the table's names and where the rest are (unknown_names_spec)
    local listed = tostring(err):match("unknown option 'ycmd' %(expected one of (.-) and %d+ more; see hyd%.states%)")
    assert.truthy(listed, tostring(err))
    local known = {}
    for _, n in ipairs(names) do known[n] = true end
    for n in listed:gmatch("[^, ]+") do assert.truthy(known[n], n) end
    -- a system has the table's first hyd_model_nstate states: the paper's six, and
    -- yvdot with a second-order spool (valve_spec), pnode with a pump (pump_spec)
    local six = { table.unpack(names, 1, 6) }
    local lin = sys:linearize{ x = 8.5 }
    assert.are.same(six, lin.states)
    local st = sys:trim{ x = 8.5 }
    for _, n in ipairs(six) do assert.is_number(st[n], n) end
    assert.is_nil(st.yvdot)
  end)

  it("converts trim's and linearize's states to SI with the table's factors", function()
    local ip = hyd.system(hyd.presets.tm101644())
    local si = hyd.system(hyd.presets.tm101644{ units = "si" })
    local a, b = ip:trim{ x = 8.5 }, si:trim{ x = 8.5 * 0.0254 }
    local la, lb = ip:linearize{ x = 8.5 }, si:linearize{ x = 8.5 * 0.0254 }
    local states = { table.unpack(hyd.states, 1, #la.states) }
    for i, st in ipairs(states) do
      assert.are.equal(a[st.name] * st.si_factor, b[st.name], st.name)
      assert.are.equal(la.op[st.name] * st.si_factor, lb.op[st.name], st.name)
      assert.are.equal(la.B[i] * st.si_factor, lb.B[i], st.name)
      for j, sj in ipairs(states) do
        assert.are.equal(la.A[i][j] * st.si_factor / sj.si_factor, lb.A[i][j])
      end
    end
  end)

  it("gives the default absolute tolerance: rtol times the scale", function()
    -- atol = rtol x scale is what an explicit per-state table of those values gives
    local sys = hyd.system(hyd.presets.tm101644())
    local cmd = 0.3 * (S.step(0.02) - S.step(0.05))
    local a = sys:simulate{ command = cmd, t_end = 0.08, solver = { rtol = 1e-5 } }
    local atol = {}
    for _, s in ipairs(hyd.states) do atol[s.name] = 1e-5 * s.scale end
    local b = sys:simulate{ command = cmd, t_end = 0.08, solver = { rtol = 1e-5, atol = atol } }
    assert.are.same(a:get("x"), b:get("x"))
    assert.are.equal(a.stats.steps, b.stats.steps)
  end)
end)

describe("docs/MODEL.md", function()
  -- section 8's tables: one row per C row, with its units (so a column or a state
  -- cannot be documented with a wrong unit, nor left out)
  local text = helpers.read(os.getenv("HYD_ROOT") and os.getenv("HYD_ROOT") .. "/docs/MODEL.md" or "docs/MODEL.md")
  local sec8 = text:match("\n## 8%. Output columns.-\n(.-)\n## ") or text:match("\n## 8%. Output columns.-\n(.*)$")
  local col_part, state_part = sec8:match("^(.-)\nThe continuous states(.*)$")
  local function rows(part)
    local out = {}
    for line in part:gmatch("[^\n]+") do
      local cells = {}
      for cell in line:gmatch("|%s*([^|]-)%s*%f[|]") do cells[#cells + 1] = cell end
      local name = cells[1] and cells[1]:match("^`([%w_]+)`$")
      if name and #cells >= 4 then out[#out + 1] = { name = name, cells = cells } end
    end
    return out
  end

  it("documents every column of the C table, in order, with its units and when", function()
    local cols = rows(col_part)
    assert.are.equal(#hyd.column_table, #cols)
    for k, c in ipairs(hyd.column_table) do
      local cells = cols[k].cells
      assert.are.equal(c.name, cols[k].name)
      assert.are.equal("`" .. c.unit .. "`", cells[2], c.name)
      assert.are.equal("`" .. c.si_unit .. "`", cells[3], c.name)
      assert.are.equal(c.when, cells[4], c.name)
    end
  end)

  it("documents every state with its units and scale", function()
    local doc = rows(state_part)
    -- the segmented lines' states as two pattern rows, `<line>_p1` ... `<line>_p16`
    local base, line = {}, {}
    for _, st in ipairs(hyd.states) do
      local kind = st.name:match("^%a+_([pq])%d+$")
      if kind then line[kind] = line[kind] or st else base[#base + 1] = st end
    end
    for kind, st in pairs(line) do
      local cells = state_part:match("\n| `<line>_" .. kind .. "1` ... `<line>_" .. kind .. "16` |([^\n]*)")
      assert.truthy(cells, kind)
      assert.truthy(cells:find("`" .. st.unit .. "` | `" .. st.si_unit .. "` | " .. string.format("%g", st.scale) .. " |", 1, true), cells)
    end
    assert.are.equal(#base, #doc)
    for k, st in ipairs(base) do
      assert.are.equal(st.name, doc[k].name)
      assert.are.equal("`" .. st.unit .. "`", doc[k].cells[2])
      assert.are.equal("`" .. st.si_unit .. "`", doc[k].cells[3])
      assert.are.equal(st.scale, tonumber(doc[k].cells[4]))
    end
  end)
end)
