-- collector_spec.lua: runs dropped without run:close() do not pile up (issue 12
-- item 9). A run's rows are C memory (l_run.c run_account tells the collector
-- about them); a loop of runs that only keeps the last one must stay within a
-- small factor of the same loop closing each run. Measured in a child hydlua by
-- its peak VmRSS (/proc/self/status): memory, not time. Sanitizer builds keep
-- freed memory in quarantine, so their RSS says nothing here: pending there.
local helpers = require "helpers"

local LOOP = [[
local hyd = require "hyd"
local asan = false
for l in io.lines("/proc/self/maps") do if l:find("libasan", 1, true) then asan = true end end
local sys = hyd.system(hyd.presets.tm101644())
local close = %s
local function rss()
  for l in io.lines("/proc/self/status") do
    local v = l:match("^VmRSS:%%s*(%%d+)") if v then return tonumber(v) end
  end
end
local peak = 0
for i = 1, 1500 do
  -- 1001 rows of 24 columns: 192 kB of C memory per run
  local run = sys:simulate{ command = 0.3, t_end = 0.01, output_dt = 1e-5 }
  assert(run:max("x") > 0)
  if close then run:close() end
  if i %% 100 == 0 then peak = math.max(peak, rss()) end
end
print(asan, peak)
]]

local function peak(close)
  local r = helpers.hydlua({ "-e", LOOP:format(tostring(close)) })
  assert.are.equal(0, r.code, r.stderr)
  local asan, kb = r.stdout:match("^(%a+)\t(%d+)")
  return asan == "true", tonumber(kb)
end

describe("the collector", function()
  it("counts a run's rows: 1500 dropped runs stay within 2x of closing each", function()
    local asan, closed = peak(true)
    if asan then pending("sanitizer build (quarantined frees)") return end
    local _, dropped = peak(false)
    io.stderr:write(("[collector_spec] peak VmRSS: %d kB closing each run, %d kB dropping them\n")
      :format(closed, dropped))
    -- before: ~30 MB dropped against ~4 MB closed; 2x plus 2 MB of allocator slack
    assert.is_true(dropped <= 2 * closed + 2048,
      ("dropped runs peak at %d kB, closed ones at %d kB"):format(dropped, closed))
  end)
end)
