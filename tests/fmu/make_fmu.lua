-- make_fmu.lua DIR: the test setup of tests/fmu/test_fmu.c (run by ctest under
-- hydlua): exports the paper's system as DIR/actuator.fmu with hyd.fmu.export,
-- and writes the runs the FMU must reproduce, from sys:simulate: case 1 as
-- DIR/case1.csv, and with one parameter changed (DIR/change.txt names it and its
-- value) as DIR/case1_changed.csv.
local hyd = require("hyd")
local S = hyd.signal
local dir = assert(arg[1], "usage: make_fmu.lua DIR")
assert(hyd.core.mkdir_p(dir))

local p = hyd.presets.tm101644()
local ok, err = hyd.fmu.export(p, dir .. "/actuator.fmu", { name = "TM101644Actuator" })
assert(ok, err)

local cols = { "t", "yv", "x", "xdot", "pcap", "prod", "pacc" }
local case1 = 0.3 * (S.step(0.2) - S.step(0.7))
local function run(q, path)
  local r = hyd.system(q):simulate{ command = case1, t_end = 1.0, output_dt = 1e-3 }
  assert(r.status == "ok", r.message)
  assert(r:write_csv(path, cols))
end
run(p, dir .. "/case1.csv")

-- the change: half the load, a run that differs from case 1 everywhere after 0.2 s
local changed = { section = "actuator", key = "weight_load", value = p.actuator.weight_load / 2 }
run(hyd.merge(p, { [changed.section] = { [changed.key] = changed.value } }), dir .. "/case1_changed.csv")
assert(hyd.core.write_file(dir .. "/change.txt",
  string.format("%s.%s %s\n", changed.section, changed.key, hyd.core.fmt(changed.value))))

-- Several axes on one supply (tests/fmu/test_fmu_axes.c): two axes of 2 and 2.5 in
-- bore on the paper's accumulator, each its own command and the elevator a load,
-- as DIR/axes.fmu, and the run sys:simulate gives them (DIR/axes.csv); three
-- identical axes on an ideal supply (DIR/ideal3.fmu) and the one-axis set they
-- copy (DIR/ideal1.fmu), whose outputs each of the three must give.
local two = hyd.merge(p, { axes = { aileron = {}, elevator = { actuator = { bore = 2.5 } } } })
ok, err = hyd.fmu.export(two, dir .. "/axes.fmu", { name = "TwoAxes" })
assert(ok, err)
local r = hyd.system(two):simulate{
  command = { aileron = case1, elevator = 0.2 * (S.step(0.3) - S.step(0.7)) },
  load_force = { elevator = -400 * S.step(0.5) }, t_end = 1.0, output_dt = 1e-3 }
assert(r.status == "ok", r.message)
local axcols = { "t", "pacc" }
for _, a in ipairs { "aileron", "elevator" } do
  for _, c in ipairs { "yv", "x", "xdot", "pcap", "prod" } do axcols[#axcols + 1] = a .. "." .. c end
end
assert(r:write_csv(dir .. "/axes.csv", axcols))

local ideal = hyd.merge(p, { supply = { kind = "ideal" } })
ok, err = hyd.fmu.export(ideal, dir .. "/ideal1.fmu", { name = "Ideal1", parameters = { "valve.deadband" } })
assert(ok, err)
ok, err = hyd.fmu.export(hyd.merge(ideal, { axes = { a = {}, b = {}, c = {} } }), dir .. "/ideal3.fmu",
  { name = "Ideal3", parameters = { "supply.pressure", "axes.b.valve.deadband" } })
assert(ok, err)
