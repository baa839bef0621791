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
