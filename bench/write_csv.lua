-- bench/write_csv.lua: run:write_csv of case 1 (1001 rows, the paper model's 24
-- columns) N times into path: median and minimum CPU time (os.clock: formatting)
-- and wall time (core.clock: with the one writer's fsync and rename). Measures,
-- never asserts.   hydlua bench/write_csv.lua [path=out/write_csv.csv] [n=101]
local hyd = require("hyd")
local S = hyd.signal
local path, n = arg and arg[1] or "out/write_csv.csv", tonumber(arg and arg[2]) or 101
local run = hyd.system(hyd.presets.tm101644()):simulate{
  command = 0.3 * (S.step(0.2) - S.step(0.7)), t_end = 1.0, output_dt = 1e-3 }
local names = { "t", "ycmd", "yv", "y", "x", "xdot", "xddot", "xg", "pcap", "prod", "pacc", "qcap",
  "qrod", "qsup", "qret", "qcapg", "qrodg", "qsupg", "qretg", "ql", "stuck", "delvol", "ftotl", "fcf" }
local dir = path:match("^(.*)/[^/]*$")
if dir then hyd.core.mkdir_p(dir) end
local cpu, wall = {}, {}
for i = 1, n do
  local c, w = os.clock(), hyd.core.clock()
  assert(run:write_csv(path, names))
  cpu[i], wall[i] = (os.clock() - c) * 1e3, (hyd.core.clock() - w) * 1e3
end
table.sort(cpu)
table.sort(wall)
local f = assert(io.open(path, "rb"))
local size = #f:read("a")
f:close()
print(string.format("write_csv: %d rows x %d columns, %d bytes; cpu median %.2f ms (min %.2f), "
  .. "wall median %.2f ms (min %.2f), %d writes", #run, #names, size, cpu[(n + 1) // 2], cpu[1],
  wall[(n + 1) // 2], wall[1], n))
