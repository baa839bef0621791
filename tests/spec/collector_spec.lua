-- collector_spec.lua: runs dropped without run:close() do not pile up (issue 12
-- item 9). A run's rows are C memory (l_run.c run_account tells the collector
-- about them); a loop of runs that only keeps the last one must stay within a
-- small factor of the same loop closing each run, also when one variable keeps
-- the last run while the next is made (`run = sys:simulate(...)`: each run is
-- old by the generational collector's next minor collection, and only a major
-- one frees it; before issue 17 ~100 runs, 34 MB, piled up so). Measured in a child hydlua by
-- its peak VmRSS (/proc/self/status): memory, not time. Sanitizer builds keep
-- freed memory in quarantine, so their RSS says nothing here: pending there.
local helpers = require "helpers"

local LOOP = [[
local hyd = require "hyd"
local asan = false
for l in io.lines("/proc/self/maps") do if l:find("libasan", 1, true) then asan = true end end
local sys = hyd.system(hyd.presets.tm101644())
local close, keep_last = %s, %s
local function rss()
  for l in io.lines("/proc/self/status") do
    local v = l:match("^VmRSS:%%s*(%%d+)") if v then return tonumber(v) end
  end
end
local peak = 0
local opts = { command = 0.3, t_end = 0.01, output_dt = 1e-5 }   -- 1001 rows: 344 kB of C memory
local last
for i = 1, 1500 do
  local run
  if keep_last then last = sys:simulate(opts); run = last else run = sys:simulate(opts) end
  assert(run:max("x") > 0)
  if close then run:close() end
  if i %% 100 == 0 then peak = math.max(peak, rss()) end
end
print(asan, peak)
]]

local function peak(close, keep_last)
  local r = helpers.hydlua({ "-e", LOOP:format(tostring(close), tostring(keep_last == true)) })
  assert.are.equal(0, r.code, r.stderr)
  local asan, kb = r.stdout:match("^(%a+)\t(%d+)")
  return asan == "true", tonumber(kb)
end

describe("the collector", function()
  it("counts a run's rows: 1500 dropped runs stay within 2x of closing each", function()
    local asan, closed = peak(true)
    if asan then pending("sanitizer build (quarantined frees)") return end
    local _, dropped = peak(false)
    local _, kept = peak(false, true)
    io.stderr:write(("[collector_spec] peak VmRSS: %d kB closing each run, %d kB dropping "
      .. "them, %d kB keeping the last in one variable\n"):format(closed, dropped, kept))
    -- before: ~30 MB dropped against ~4 MB closed; 2x plus 2 MB of allocator slack
    for what, kb in pairs({ dropped = dropped, ["kept in one variable"] = kept }) do
      assert.is_true(kb <= 2 * closed + 2048,
        ("%s runs peak at %d kB, closed ones at %d kB"):format(what, kb, closed))
    end
  end)
end)
