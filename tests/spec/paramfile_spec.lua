-- paramfile_spec.lua: hyd.params.save / hyd.params.load (issue 18): a readable
-- table literal with units from the schema, read back equal (bit for bit), parsed
-- without running anything, errors naming the file and the line.
local helpers = require("helpers")
local hyd = require("hyd")

local function same_bits(a, b, where)
  assert.are.equal(type(a), type(b), where)
  if type(a) == "table" then
    for k, v in pairs(a) do same_bits(v, b[k], where .. "." .. tostring(k)) end
    for k in pairs(b) do assert.is_not_nil(a[k], where .. "." .. tostring(k) .. " appeared") end
  else
    assert.are.equal(math.type(a), math.type(b), where)
    assert.are.equal(a, b, where)
  end
end

local function write(path, text)
  local f = assert(io.open(path, "w")); f:write(text); f:close()
end

describe("hyd.params.save and load", function()
  local dir = helpers.tmpdir()

  for _, opts in ipairs { { variant = "table1" }, { variant = "listing" }, { units = "si" } } do
    it("round-trips the preset exactly (" .. (opts.units or opts.variant) .. ")", function()
      local p = hyd.presets.tm101644(opts)
      -- values that need all 17 digits, and an enum
      p.valve.deadband = 0.1 + 0.2
      p.actuator.end_stop = "inelastic"
      local path = dir .. "/p.lua"
      assert.is_true(hyd.params.save(p, path))
      local q = assert(hyd.params.load(path))
      same_bits(p, q, "p")
      local a = hyd.system(p):simulate{ command = 0.3 * hyd.signal.step(0.01), t_end = 0.05 }
      local b = hyd.system(q):simulate{ command = 0.3 * hyd.signal.step(0.01), t_end = 0.05 }
      assert.are.same(a:get("x"), b:get("x"))
    end)
  end

  it("writes one field a line in the schema's order, with its unit and meaning from the schema", function()
    local path = dir .. "/units.lua"
    assert(hyd.params.save(hyd.presets.tm101644(), path))
    local text = helpers.read(path)
    local last = 0
    for _, row in ipairs(hyd.params.schema) do
      local p = hyd.presets.tm101644()
      if p[row.section][row.key] ~= nil then
        -- after the previous field: a key like kind is in more than one section
        local i = text:find("\n    " .. row.key .. " = [^\n]*%-%- %[" .. row.unit:gsub("%p", "%%%0") .. "%]", last + 1)
        assert.truthy(i, row.path)
        assert.truthy(text:find(row.meaning, i, true), row.path)
        assert.is_true(i > last, row.path .. " out of order")
        last = i
      end
    end
    local si = dir .. "/si.lua"
    assert(hyd.params.save(hyd.presets.tm101644 { units = "si" }, si))
    assert.truthy(helpers.read(si):find("bore = 0.0508,  -- [m], CYDIA", 1, true))
  end)

  it("refuses an invalid set without writing", function()
    local p = hyd.presets.tm101644()
    p.actuator.bore = -1
    local path = dir .. "/never.lua"
    assert.error_matches(function() hyd.params.save(p, path) end, "hyd.params.save: actuator.bore = -1", 1, true)
    assert.is_nil(io.open(path))
  end)

  it("runs no code: a call, a loop or a global is a syntax error naming the file and line", function()
    local path = dir .. "/evil.lua"
    _G.PARAMFILE_RAN = nil
    write(path, "return {\n  name = 'x',\n  valve = os.exit(3),\n}\n")
    local p, err = hyd.params.load(path)
    assert.is_nil(p)
    assert.matches(path:gsub("%p", "%%%0") .. ":3: ", err)
    write(path, "PARAMFILE_RAN = true\nreturn {}\n")
    p, err = hyd.params.load(path)
    assert.is_nil(p)
    assert.matches(":1: ", err)
    assert.is_nil(_G.PARAMFILE_RAN)
    write(path, "while true do end")
    assert.is_nil((hyd.params.load(path)))
  end)

  it("names the line of a field whose value is refused, and the file for a missing one", function()
    local path = dir .. "/bad.lua"
    assert(hyd.params.save(hyd.presets.tm101644(), path))
    local text = helpers.read(path):gsub("bore = [%d.]+", "bore = -2")
    write(path, text)
    local line = 0
    for l in text:gmatch("[^\n]*\n") do
      line = line + 1
      if l:find("bore = -2", 1, true) then break end
    end
    local p, err = hyd.params.load(path)
    assert.is_nil(p)
    assert.truthy(err:find(path .. ":" .. line .. ": actuator.bore = -2", 1, true), err)
    p, err = hyd.params.load(dir .. "/none.lua")
    assert.is_nil(p)
    assert.truthy(err:find("none.lua", 1, true), err)
    write(path, "return { valve = { rated_flow = 40.0,, } }")
    p, err = hyd.params.load(path)
    assert.is_nil(p)
    assert.matches(":1: expected a field name", err)
    write(path, "return { valve = { tau = 'unfinished } }")
    assert.matches(":1: unfinished string", select(2, hyd.params.load(path)))
  end)
end)
