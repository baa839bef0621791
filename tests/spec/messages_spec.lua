-- messages_spec.lua: the messages of issue 12 item 8, each as the user meets it:
-- from_csv on a directory (function and path named, nil plus message), a UTF-8
-- byte order mark in a CSV header (stripped), RK4 and driver failures without a
-- "(CVODE flag -1)" that CVODE never said, a t_end too short to sample, NaN
-- given to run:at, and a hydlua -i line longer than the old 511-byte buffer.
local hyd = require "hyd"
local sweep = require "hyd.sweep"
local helpers = require "helpers"
local S = hyd.signal

local sys = hyd.system(hyd.presets.tm101644())
local case1 = hyd.presets.tm101644_cases()[1].command

local write = helpers.write

describe("messages", function()
  it("from_csv on a directory: nil, the function and the path", function()
    local dir = helpers.tmpdir()
    local sig, msg = S.table.from_csv(dir)
    assert.is_nil(sig)
    assert.are.equal("hyd.signal.table.from_csv: " .. dir .. ": Is a directory", msg)
    -- a missing file reads the same way
    sig, msg = S.table.from_csv(dir .. "/none.csv")
    assert.is_nil(sig)
    assert.matches("^hyd%.signal%.table%.from_csv: .*none%.csv: No such file", msg)
  end)

  it("strips a UTF-8 byte order mark from a CSV header", function()
    local path = helpers.tmpdir() .. "/bom.csv"
    write(path, "\239\187\191t,v\n0,0\n1,2\n")
    local sig, msg = S.table.from_csv(path, "t", "v")
    assert.is_truthy(sig, msg)
    assert.are.equal(1, sig(0.5))
    -- and a study's CSV read back with one
    local st = sweep{ vary = { ["valve.bandwidth_hz"] = { 20, 25 } }, command = case1, t_end = 0.1,
      outputs = { xmax = "max:x" }, workers = 1, progress = false }
    local p2 = helpers.tmpdir() .. "/study.csv"
    assert(st:write_csv(p2))
    write(p2, "\239\187\191" .. helpers.read(p2))
    assert.are.equal(2, #sweep.read_csv(p2))
  end)

  it("cites a CVODE flag only where CVODE failed (not RK4, not the driver)", function()
    local rk = sys:simulate{ command = case1, t_end = 1, solver = { method = "rk4", dt = 1e-3, max_steps = 10 } }
    assert.are.equal("failed", rk.status)
    assert.are.equal("solver failed at t = 0.01 s: more than max_steps = 10 steps", rk.message)
    local ev = sys:simulate{ command = case1, t_end = 1, solver = { max_events = 3 } }
    assert.matches("^solver failed at t = [%d.]+ s: more than max_events = 3 events", ev.message)
    local cv = sys:simulate{ command = case1, t_end = 1, solver = { rtol = 1e-300 } }
    assert.matches("^solver failed at t = 0%.0+ s %(CVODE flag %-2%): CVode: ", cv.message)
    -- a sweep's rows say the same
    local st = sweep{ vary = { ["valve.bandwidth_hz"] = { 25 } }, command = case1, t_end = 1,
      solver = { method = "rk4", dt = 1e-3, max_steps = 10 }, outputs = { xmax = "max:x" },
      workers = 1, progress = false }
    assert.are.equal(rk.message, st.rows[1].message)
  end)

  it("says what is wrong with a t_end too short to sample", function()
    local ok, err = pcall(sys.simulate, sys, { command = case1, t_end = 5e-324 })
    assert.is_false(ok)
    assert.matches("t_end = 5e%-324 s is too short to sample: its output_dt %(t_end / 1000%) is 0", err)
    assert.is_nil(err:find("inf", 1, true))
    ok, err = pcall(sys.simulate, sys, { command = case1, t_end = 1, output_dt = 5e-324 })
    assert.is_false(ok)
    assert.matches("t_end = 1 s with output_dt = 5e%-324 s is more than 1e8 samples", err)
  end)

  it("refuses NaN in run:at", function()
    local run = sys:simulate{ command = case1, t_end = 0.1 }
    local ok, err = pcall(run.at, run, 0 / 0, "x")
    assert.is_false(ok)
    assert.matches("run:at: t is NaN", err)
    assert.is_nil(err:find("-nan", 1, true))
  end)

  it("hydlua -i reads a line longer than 511 bytes as one line", function()
    local long = ("x = %q"):format(("a"):rep(2000))
    local r = helpers.hydlua({ "-i" }, { stdin = long .. "\nprint(#x)\n" })
    assert.are.equal(0, r.code, r.stderr)
    assert.matches("\n?> 2000\n", r.stdout)
    assert.are.equal("", r.stderr)
  end)
end)
