-- interrupt_spec.lua: SIGINT/SIGTERM stop C work (issue 12 item 2). Each case
-- starts a child (hydlua, or a stock lua5.4 loading hyd.core) on a run or sweep
-- that would take many seconds, sends it a real signal from a shell wrapper after
-- 0.5 s, and checks how it ended: exit status, message, the CSV the script would
-- have written after the run absent. The wrapper also prints the time from the
-- signal to the child's exit; it is reported, never asserted (no wall-clock
-- assertions), and bench/interrupt.sh measures it properly.
local helpers = require "helpers"

-- A run that takes seconds: a 5 Hz sine command for 1000 s (BDF: 3.5 million
-- steps, ~4 s on an optimised SUNDIALS, ~6 s on Debian's). With the default
-- budgets it ended at max_events after 116 s of it, in 0.5-0.7 s: before the
-- signal, on an optimised SUNDIALS (issue 17). Rows every 10 ms: 34 MB, not 344.
local LONG_RUN = [[
local hyd = require "hyd"
local S = hyd.signal
local sys = hyd.system(hyd.presets.tm101644())
local run = sys:simulate{ command = 0.3 * S.sine{ amp = 1, freq_hz = 5 }, t_end = 1000,
  output_dt = 0.01, solver = %s }
run:write_csv("out.csv")
print("finished", run.status)
]]

-- A sweep of 8 long runs on 2 workers (C signal), or one by one (Lua function).
local LONG_SWEEP = [[
local hyd = require "hyd"
local S = hyd.signal
local cmd = %s
local st = hyd.sweep{ vary = { ["valve.bandwidth_hz"] = { 20, 25, 30, 35, 40, 45, 50, 55 } },
  command = cmd, t_end = 200, outputs = { xmax = "max:x" }, workers = 2, progress = false }
st:write_csv("out.csv")
print("finished", #st)
]]

local SIN_FN = "function(t) return 0.3 * math.sin(2 * math.pi * 5 * t) end"
local SIN_SIG = "0.3 * S.sine{ amp = 1, freq_hz = 5 }"

-- Runs `prog -e code` in a fresh directory, sends sig after 0.5 s; returns
-- { code =, stdout =, stderr =, cwd =, ms = signal-to-exit latency }.
local function interrupt(prog, code, sig)
  local dir = helpers.tmpdir()
  local f = assert(io.open(dir .. "/script.lua", "wb"))
  f:write(code)
  f:close()
  local sh = ([[%s script.lua & pid=$!
sleep 0.5
t0=$(date +%%s%%N)
kill -%s $pid
wait $pid
rc=$?
t1=$(date +%%s%%N)
echo "latency_ms=$(( (t1 - t0) / 1000000 ))" >&2
exit $rc]]):format(prog, sig or "INT")
  local r = helpers.run({ "sh", "-c", sh }, { cwd = dir })
  r.ms = tonumber(r.stderr:match("latency_ms=(%d+)"))
  io.stderr:write(("[interrupt_spec] %s %s: exit %d, %s ms from signal to exit\n")
    :format(prog:match("(%w+[%w.]*)'?$"), sig or "INT", r.code, tostring(r.ms)))
  return r
end

local function exists(path)
  local f = io.open(path, "rb")
  if f then f:close() end
  return f ~= nil
end

local hydlua = helpers.quote(helpers.HYDLUA)

describe("SIGINT and SIGTERM", function()
  it("stop a long CVODE run under hydlua: exit 130, 'interrupted!', no CSV", function()
    local r = interrupt(hydlua, LONG_RUN:format("{ max_steps = 1e9, max_events = 1e9 }"))
    assert.are.equal(130, r.code, r.stderr)
    assert.matches("hydlua: .*interrupted!", r.stderr)
    assert.is_nil(r.stdout:find("finished", 1, true))
    assert.is_false(exists(r.cwd .. "/out.csv"))
  end)

  it("stop a long RK4 run under hydlua; SIGTERM exits 143", function()
    local r = interrupt(hydlua, LONG_RUN:format('{ method = "rk4", dt = 1e-5 }'), "TERM")
    assert.are.equal(143, r.code, r.stderr)
    assert.matches("interrupted!", r.stderr)
    assert.is_false(exists(r.cwd .. "/out.csv"))
  end)

  it("stop every worker of a sweep: exit 130, no study CSV", function()
    local r = interrupt(hydlua, LONG_SWEEP:format(SIN_SIG))
    assert.are.equal(130, r.code, r.stderr)
    assert.matches("interrupted", r.stderr)
    assert.is_nil(r.stdout:find("finished", 1, true))
    assert.is_false(exists(r.cwd .. "/out.csv"))
  end)

  it("stop a sweep of a Lua function command: not one failed row and exit 0", function()
    local r = interrupt(hydlua, LONG_SWEEP:format(SIN_FN))
    assert.are.equal(130, r.code, r.stderr)
    assert.matches("interrupted", r.stderr)
    assert.is_nil(r.stdout:find("finished", 1, true))
    assert.is_false(exists(r.cwd .. "/out.csv"))
  end)

  it("leave the run with status 'interrupted' and its rows when the script goes on", function()
    -- The Lua command sends the signal to its own process at t = 0.3 s: lua.c's
    -- (and hydlua's) hook then fires inside the command, the one place Lua runs,
    -- and the run comes back interrupted with the rows up to there.
    local code = [[
local hyd = require "hyd"
local pid = io.open("/proc/self/stat"):read("n")
local sent = false
local run = hyd.system(hyd.presets.tm101644()):simulate{ t_end = 1000, output_dt = 0.01,
  command = function(t)
    if t > 0.3 and not sent then sent = true; io.popen("kill -INT " .. pid):close() end
    return 0.3
  end }
print(run.status, #run, run:get("t")[#run], run.message)
]]
    local r = helpers.hydlua({ "-e", code })
    assert.are.equal(0, r.code, r.stderr)
    local status, n, tlast = r.stdout:match("^(%S+)\t(%d+)\t(%S+)\t")
    assert.are.equal("interrupted", status, r.stdout .. r.stderr)
    -- the rows on the 0.01 s grid up to where the signal came (just after 0.3 s)
    assert.is_true(tonumber(tlast) >= 0.25 and tonumber(tlast) < 1, r.stdout)
    assert.are.equal(math.floor(tonumber(tlast) / 0.01 + 0.5) + 1, tonumber(n))
    assert.matches("interrupted at t = ", r.stdout)
  end)

  it("stop C work when hyd.core is loaded into a stock lua5.4", function()
    if package.preload["hyd.core"] or not os.execute("command -v lua5.4 >/dev/null 2>&1") then
      pending("runs under lua5.4 (which sets LD_PRELOAD for a sanitizer build)")
      return
    end
    -- the child runs in another directory: relative entries made absolute
    local function abs(path)
      return (path:gsub("[^;]+", function(e) return e:sub(1, 1) == "/" and e or helpers.root .. "/" .. e end))
    end
    local env = ("LUA_PATH=%s LUA_CPATH=%s lua5.4"):format(helpers.quote(abs(package.path)),
      helpers.quote(abs(package.cpath)))
    local r = interrupt(env, LONG_SWEEP:format(SIN_SIG))
    assert.are.equal(1, r.code, r.stderr)               -- lua.c's status for an error
    assert.matches("lua5.4: .*interrupted", r.stderr)
    assert.is_false(exists(r.cwd .. "/out.csv"))
    -- SIGTERM, whose default lua5.4 keeps: the process ends by it, the C work wound down
    r = interrupt(env, LONG_RUN:format("{ max_steps = 1e9, max_events = 1e9 }"), "TERM")
    assert.are.equal(143, r.code, r.stderr)
    assert.is_false(exists(r.cwd .. "/out.csv"))
  end)
end)
