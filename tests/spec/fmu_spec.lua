-- fmu_spec.lua: hyd.fmu.export and `hydlua --fmu` (issue 19): the archive and what
-- it holds, refusals by name, a GUID that follows what was exported, the atomic
-- writer. What the FMU computes is tests/fmu/test_fmu.c's (an importer's view).
local helpers = require("helpers")
local hyd = require("hyd")

-- The names in the archive at path (unzip -Z1) and one member's text (unzip -p).
local function members(path)
  local r = helpers.run { "unzip", "-Z1", path }
  assert.are.equal(0, r.code, r.stderr)
  local t = {}
  for l in r.stdout:gmatch("[^\n]+") do t[#t + 1] = l end
  return t
end
local function member(path, name)
  local r = helpers.run { "unzip", "-p", path, name }
  assert.are.equal(0, r.code, r.stderr)
  return r.stdout
end

describe("hyd.fmu.export", function()
  local p = hyd.presets.tm101644()

  it("writes a zip with modelDescription.xml, the binary and the resource, atomically", function()
    local dir = helpers.tmpdir()
    local path = dir .. "/a.fmu"
    local ok, guid, n = hyd.fmu.export(p, path, { name = "Act", outputs = { "x", "pcap" },
      parameters = { "valve.bandwidth_hz", "actuator.weight_load" } })
    assert.is_true(ok, guid)
    assert.are.same({ "modelDescription.xml", "binaries/linux64/Act.so", "resources/hydfmu.txt" },
      members(path))
    assert.are.equal(2 + 2 + 2, n)   -- ycmd, load_force; x, pcap; two parameters
    local xml = member(path, "modelDescription.xml")
    assert.truthy(xml:find('guid="' .. guid .. '"', 1, true))
    assert.truthy(xml:find('modelIdentifier="Act"', 1, true))
    assert.truthy(xml:find('name="actuator.weight_load" valueReference="6" causality="parameter" '
      .. 'variability="tunable"', 1, true))
    -- the start value is p's, and x's unit is declared with its SI base unit
    assert.truthy(xml:find('<Real unit="lbf" start="2000"/>', 1, true))
    assert.truthy(xml:find('<Unit name="in">\n      <BaseUnit m="1" factor="0.0254"/>', 1, true))
    assert.truthy(member(path, "resources/hydfmu.txt"):find("guid " .. guid, 1, true))
    -- the binary is the build's, byte for byte
    assert.are.equal(helpers.read(hyd.core.fmu_binary()), member(path, "binaries/linux64/Act.so"))
    -- nothing left beside it but the FMU
    local left = {}
    for f in require("lfs").dir(dir) do if f ~= "." and f ~= ".." then left[#left + 1] = f end end
    assert.are.same({ "a.fmu" }, left)
  end)

  it("gives the same GUID for the same export, another for another start value", function()
    local dir = helpers.tmpdir()
    local _, g1 = hyd.fmu.export(p, dir .. "/1.fmu")
    local _, g2 = hyd.fmu.export(p, dir .. "/2.fmu")
    local _, g3 = hyd.fmu.export(hyd.merge(p, { accumulator = { volume = 2 } }), dir .. "/3.fmu")
    assert.are.equal(g1, g2)
    assert.are_not.equal(g1, g3)
    assert.are.equal(helpers.read(dir .. "/1.fmu"), helpers.read(dir .. "/2.fmu"))
  end)

  it("exports by default every column of a run but t and ycmd, and every numeric field", function()
    local outs, pars = hyd.fmu.default_outputs(p), hyd.fmu.default_parameters(p)
    local n = 0
    for _, c in ipairs(hyd.column_table) do
      if c.when == "always" and c.name ~= "t" and c.name ~= "ycmd" then n = n + 1 end
    end
    assert.are.equal(n, #outs)
    for _, name in ipairs(pars) do
      local f = hyd.params.field(name:match("^(.-)%.(.*)$"))
      assert.truthy(f, name)
      assert.is_true(f.rule ~= "enum" and f.rule ~= "order", name)
    end
    -- of valve.tau and valve.bandwidth_hz, the one the set gives
    local has = {}
    for _, name in ipairs(pars) do has[name] = true end
    assert.is_true(has["valve.bandwidth_hz"] ~= has["valve.tau"])
  end)

  it("refuses bad names and options naming them", function()
    local path = helpers.tmpdir() .. "/x.fmu"
    helpers.raises("output 'xx'", hyd.fmu.export, p, path, { outputs = { "xx" } })
    helpers.raises("output 't'", hyd.fmu.export, p, path, { outputs = { "t" } })
    helpers.raises("input 'pcap'", hyd.fmu.export, p, path, { inputs = { "pcap" } })
    helpers.raises("parameter 'valve.order'", hyd.fmu.export, p, path, { parameters = { "valve.order" } })
    helpers.raises("parameter 'supply.kind'", hyd.fmu.export, p, path, { parameters = { "supply.kind" } })
    helpers.raises("parameter 'valve.bandwith_hz'", hyd.fmu.export, p, path,
      { parameters = { "valve.bandwith_hz" } })
    helpers.raises("'x' given twice", hyd.fmu.export, p, path, { outputs = { "x", "x" } })
    helpers.raises("name = 1abc", hyd.fmu.export, p, path, { name = "1abc" })
    helpers.raises("tolerance = 2", hyd.fmu.export, p, path, { tolerance = 2 })
    helpers.raises("unknown option 'output'; did you mean outputs?", hyd.fmu.export, p, path,
      { output = { "x" } })
    helpers.raises("actuator.rod = 3", hyd.fmu.export, hyd.merge(p, { actuator = { rod = 3 } }), path)
    assert.is_nil(io.open(path, "rb"))   -- nothing written
  end)

  -- a set with axes: one FMU of the system, its names a run's (stepping it is
  -- tests/fmu/test_fmu_axes.c's)
  local two = hyd.merge(p, { axes = { aileron = {}, elevator = { actuator = { bore = 2.5 } } } })
  it("exports a set with axes, its variables named as the run's columns", function()
    local path = helpers.tmpdir() .. "/two.fmu"
    assert.is_true((hyd.fmu.export(two, path)))
    local xml, res = member(path, "modelDescription.xml"), member(path, "resources/hydfmu.txt")
    local run = hyd.system(two):simulate{ command = { aileron = 0 }, t_end = 0.01 }
    local names, vrs = {}, {}
    for name, vr in xml:gmatch('name="([^"]+)" valueReference="(%d+)"') do
      assert.is_nil(names[name], name)
      assert.is_nil(vrs[vr], vr)
      names[name], vrs[vr] = true, true
    end
    -- every output is a column of the run; the inputs are each axis's
    for name, causality in xml:gmatch('name="([^"]+)" valueReference="%d+" causality="(%a+)"') do
      if causality == "output" then assert.truthy(run:get(name), name) end
      if causality == "input" then assert.truthy(name:match("^%a+%.ycmd$") or name:match("^%a+%.load_force$"), name) end
    end
    for _, n in ipairs { "aileron.ycmd", "elevator.load_force", "aileron.x", "elevator.pcap", "pacc", "qsup",
      "aileron.qsup", "axes.elevator.actuator.bore", "supply.pressure" } do
      assert.is_true(names[n], n)
    end
    for _, n in ipairs { "x", "ycmd", "aileron.pacc", "actuator.bore", "axes.aileron.supply.pressure" } do
      assert.is_nil(names[n], n)
    end
    assert.truthy(xml:find('name="axes.elevator.actuator.bore" valueReference="%d+" causality="parameter"'
      .. '[^>]*>%s*<Real unit="in" start="2.5"'))
    assert.truthy(res:find("\naxis aileron\naxis elevator\n", 1, true))
    -- the defaults: each per-axis column and input once per axis, the shared ones once
    local outs = hyd.fmu.default_outputs(two, { "aileron", "elevator" }, { p, p })
    local n = 0
    for _, name in ipairs(outs) do n = n + (name:match("^aileron%.") and 1 or 0) end
    local per_axis = 0
    for _, c in ipairs(hyd.column_table) do
      if c.when == "always" and c.name ~= "t" and c.name ~= "ycmd" and c.scope ~= "shared" then
        per_axis = per_axis + 1
      end
    end
    assert.are.equal(per_axis, n)
  end)

  it("refuses names a set with axes has not, naming them", function()
    local path = helpers.tmpdir() .. "/two_bad.fmu"
    local function bad(frag, o) helpers.raises(frag, hyd.fmu.export, two, path, o) end
    bad("output 'rudder.x': no axis 'rudder' (the set's axes: aileron, elevator)", { outputs = { "rudder.x" } })
    bad("output 'x': a column of each axis: expected '<axis>.x'", { outputs = { "x" } })
    bad("output 'aileron.pacc': pacc is the supply's", { outputs = { "aileron.pacc" } })
    bad("input 'ycmd': expected '<axis>.ycmd'", { inputs = { "ycmd" } })
    bad("input 'rudder.ycmd': no axis 'rudder'", { inputs = { "rudder.ycmd" } })
    bad("parameter 'actuator.bore': actuator is a section of each axis: expected "
      .. "'axes.<axis>.actuator.bore'", { parameters = { "actuator.bore" } })
    bad("parameter 'axes.aileron.supply.pressure': supply is a section the axes share: expected "
      .. "'supply.pressure'", { parameters = { "axes.aileron.supply.pressure" } })
    bad("parameter 'axes.rudder.valve.tau': no axis 'rudder'", { parameters = { "axes.rudder.valve.tau" } })
    bad("'aileron.x' given twice", { outputs = { "aileron.x", "aileron.x" } })
    helpers.raises("axes.elevator.actuator.rod = 3", hyd.fmu.export,
      hyd.merge(two, { axes = { elevator = { actuator = { rod = 3 } } } }), path)
    assert.is_nil(io.open(path, "rb"))   -- nothing written
  end)

  it("returns nil, message, errno when it cannot write", function()
    local ok, msg, err = hyd.fmu.export(p, helpers.tmpdir() .. "/no/such/dir/x.fmu")
    assert.is_nil(ok)
    assert.truthy(msg:find("x.fmu", 1, true))
    assert.is_number(err)
  end)
end)

describe("hydlua --fmu", function()
  it("exports the preset, or the set of --params, and says what it wrote", function()
    local dir = helpers.tmpdir()
    local r = helpers.hydlua({ "--fmu", "out.fmu", "--name", "Servo", "--outputs", "x,xdot" },
      { cwd = dir })
    assert.are.equal(0, r.code, r.stderr)
    assert.truthy(r.stdout:find("out.fmu: FMI 2.0 co-simulation FMU Servo, ", 1, true))
    assert.truthy(member(dir .. "/out.fmu", "modelDescription.xml"):find('name="xdot"', 1, true))
    local set = dir .. "/set.lua"
    assert(hyd.params.save(hyd.merge(hyd.presets.tm101644(), { accumulator = { volume = 3 } }), set))
    r = helpers.hydlua({ "--fmu", "b.fmu", "--params", set, "--parameters", "accumulator.volume" },
      { cwd = dir })
    assert.are.equal(0, r.code, r.stderr)
    assert.truthy(member(dir .. "/b.fmu", "modelDescription.xml"):find('<Real unit="gal" start="3"/>', 1, true))
  end)

  it("fails with a one-line message on a bad option or name", function()
    local r = helpers.hydlua { "--fmu", "o.fmu", "--output", "x" }
    assert.are_not.equal(0, r.code)
    assert.truthy(r.stderr:find("unknown option '--output'; did you mean --outputs?", 1, true), r.stderr)
    r = helpers.hydlua { "--fmu", "o.fmu", "--outputs", "nope" }
    assert.are_not.equal(0, r.code)
    assert.truthy(r.stderr:find("output 'nope'", 1, true), r.stderr)
    r = helpers.hydlua { "--fmu" }
    assert.are_not.equal(0, r.code)
    assert.truthy(r.stderr:find("no output file", 1, true), r.stderr)
  end)
end)
