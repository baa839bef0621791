-- sweep_spec.lua: hyd.sweep and hyd.montecarlo (lua/hyd/sweep.lua over core.sweep,
-- src/sim/sweep.c): rows equal the same runs done one by one with sys:simulate,
-- exactly; results do not depend on the worker count; shards merged equal the
-- unsharded study; a failing or invalid run is a failed row and the sweep
-- completes; Monte Carlo draws are reproducible and independent of workers.
local hyd = require "hyd"
local sweep = require "hyd.sweep"
local helpers = require "helpers"
local S = hyd.signal

local case1 = hyd.presets.tm101644_cases()[1]
local base = hyd.presets.tm101644()

-- Every kind of reduction, whole-run and windowed.
local outputs = {
  xg_max = "max:xg", xg_min = "min:xg", qcapg_abs = "absmax:qrodg", x_ptp = "ptp:x",
  xdot_mean = "mean:xdot", xg_rms = "rms:xg", t_xg_max = "tmax:xg", t_xg_min = "tmin:xg",
  x_end = "final:x", x_half = "at:0.5:x", x_odd = "at:0.4567:pcap",
  res_ptp = "ptp:xg:0.8:1", res_max = "max:x:0.75:1", steps = "stat:steps", events = "stat:events",
}

-- What each output is, computed in Lua from a run (the same arithmetic, in order).
local function expect(run, spec)
  local op, a, b, c = spec:match("^(%w+):([^:]+):?([^:]*):?([^:]*)$")
  if op == "stat" then return run.stats[a] end
  if op == "at" then return run:at(tonumber(a), b) end
  local T, V = run:get("t"), run:get(a)
  if op == "final" then return V[#V] end
  local t0, t1 = tonumber(b), tonumber(c)
  local n, sum, sumsq, imax, imin, amax = 0, 0, 0, nil, nil, 0
  for i = 1, #V do
    if not t0 or (T[i] >= t0 and T[i] <= t1) then
      local v = V[i]
      if n == 0 then imax, imin, amax = i, i, math.abs(v)
      else
        if v > V[imax] then imax = i end
        if v < V[imin] then imin = i end
        if math.abs(v) > amax then amax = math.abs(v) end
      end
      sum, sumsq, n = sum + v, sumsq + v * v, n + 1
    end
  end
  if op == "max" then return V[imax] elseif op == "min" then return V[imin]
  elseif op == "absmax" then return amax elseif op == "ptp" then return V[imax] - V[imin]
  elseif op == "mean" then return sum / n elseif op == "rms" then return math.sqrt(sumsq / n)
  elseif op == "tmax" then return T[imax] elseif op == "tmin" then return T[imin] end
  error("no reduction " .. spec)
end

local function set(p, path, v)
  local s, k = path:match("^(.-)%.(.+)$")
  p[s][k] = v
  if path == "valve.tau" then p.valve.bandwidth_hz = nil end
end

local function study(opts)
  local o = { params = base, command = case1.command, t_end = case1.t_end, output_dt = 2e-3,
              outputs = outputs, progress = false }
  for k, v in pairs(opts) do o[k] = v end
  return sweep(o)
end

local function csv_of(st)
  local path = helpers.tmpdir() .. "/study.csv"
  st:write_csv(path)
  local f = assert(io.open(path, "rb"))
  local s = f:read("a")
  f:close()
  return s, path
end

local vary = { { "valve.bandwidth_hz", { 10, 25, 100 } }, { "accumulator.volume", { 1, 5 } } }

describe("hyd.sweep", function()
  it("gives, row for row, exactly what sys:simulate gives one run at a time", function()
    for _, solver in ipairs { {}, { method = "adams", rtol = 1e-7 }, { method = "rk4", dt = 2e-4 } } do
      local st = study { vary = vary, solver = solver, workers = 2 }
      assert.are.equal(6, #st)
      assert.are.equal(0, st.failed)
      for k, row in ipairs(st.rows) do
        assert.are.equal(k, row.i)
        assert.are.equal("ok", row.status)
        local p = hyd.params.copy(base)
        set(p, "valve.bandwidth_hz", row["valve.bandwidth_hz"])
        set(p, "accumulator.volume", row["accumulator.volume"])
        local run = hyd.system(p):simulate{ command = case1.command, t_end = case1.t_end,
                                            output_dt = 2e-3, solver = solver }
        for name, spec in pairs(outputs) do
          assert.are.equal(expect(run, spec), row[name], name .. " = " .. spec .. " in row " .. k)
        end
      end
    end
  end)

  it("expands the factorial first name outermost, the last fastest; zip pairs the lists", function()
    local st = study { vary = vary, outputs = { x = "final:x" } }
    local got = {}
    for _, r in ipairs(st.rows) do got[#got + 1] = r["valve.bandwidth_hz"] .. "/" .. r["accumulator.volume"] end
    assert.are.same({ "10/1", "10/5", "25/1", "25/5", "100/1", "100/5" }, got)
    local z = study { vary = { ["valve.bandwidth_hz"] = { 10, 25 }, ["accumulator.volume"] = { 1, 5 } },
                      zip = true, outputs = { x = "final:x" } }
    assert.are.equal(2, #z)
    assert.are.equal(25, z.rows[2]["valve.bandwidth_hz"])
    assert.are.equal(5, z.rows[2]["accumulator.volume"])
    assert.are.same({ "i", "accumulator.volume", "valve.bandwidth_hz", "x", "status", "message" }, z:columns())
  end)

  it("gives identical results with 1, 2 and 4 workers", function()
    local v = { { "valve.bandwidth_hz", { 10, 20, 40, 80 } }, { "fluid.bulk_modulus", { 8e4, 1e5, 1.2e5 } } }
    local ref = csv_of(study { vary = v, workers = 1 })
    for _, w in ipairs { 2, 4 } do
      local st = study { vary = v, workers = w, chunk = 5 }   -- several chunks too
      assert.are.equal(w, st.workers)
      assert.are.equal(ref, csv_of(st))
    end
  end)

  it("splits into disjoint shards whose merge is the unsharded study, byte for byte", function()
    local v = { { "valve.bandwidth_hz", { 10, 25, 50, 100 } }, { "accumulator.volume", { 1, 2 } },
                { "actuator.rod", { 1.375, 2.5 } } }           -- half the sets are invalid
    local whole, wpath = csv_of(study { vary = v })
    local paths, seen = {}, {}
    for k = 3, 1, -1 do                                          -- any order
      local st = study { vary = v, shard = { k, 3 } }
      assert.are.same({ k, 3 }, st.shard)
      for _, r in ipairs(st.rows) do
        assert.are.equal(k - 1, (r.i - 1) % 3)
        assert.is_nil(seen[r.i])
        seen[r.i] = true
      end
      local _, path = csv_of(st)
      paths[#paths + 1] = path
    end
    local out = helpers.tmpdir() .. "/merged.csv"
    local merged = sweep.merge(paths, out)
    assert.are.equal(16, #merged)
    local f = assert(io.open(out, "rb"))
    assert.are.equal(whole, f:read("a"))
    f:close()
    -- a shard left out, or one given twice, is an error
    assert.has_error(function() sweep.merge({ paths[1], paths[2] }) end)
    assert.has_error(function() sweep.merge({ paths[1], paths[1], paths[2], paths[3] }) end)
    -- and read_csv gives the rows back
    local back = sweep.read_csv(wpath)
    assert.are.equal(whole, (csv_of(back)))
  end)

  it("records a failed run in its row, with run.message's words, and completes", function()
    -- Steps differ with the valve's bandwidth (about 650 to 780 for case 1): a budget
    -- between them fails some rows and not others.
    local solver = { max_steps = 700 }
    local st = study { vary = vary, solver = solver, output_dt = 1e-3 }
    assert.are.equal(6, #st)
    local nfail = 0
    for _, row in ipairs(st.rows) do
      local p = hyd.params.copy(base)
      set(p, "valve.bandwidth_hz", row["valve.bandwidth_hz"])
      set(p, "accumulator.volume", row["accumulator.volume"])
      local run = hyd.system(p):simulate{ command = case1.command, t_end = case1.t_end,
                                          output_dt = 1e-3, solver = solver }
      assert.are.equal(run.status, row.status)
      assert.are.equal(run.message, row.message)
      if row.status == "failed" then
        nfail = nfail + 1
        assert.matches("max_steps = 700", row.message)
        assert.is_nil(row.xg_max)
      else
        assert.are.equal(run:max("xg"), row.xg_max)
      end
    end
    assert.is_true(nfail > 0 and nfail < 6, "some rows fail, some do not: " .. nfail)
    assert.are.equal(nfail, st.failed)
    local xg = st:get("xg_max")
    assert.are.equal(6, #xg)                      -- NaN where the run failed
  end)

  it("makes an invalid parameter set a failed row naming the field", function()
    local st = study { vary = { ["actuator.rod"] = { 1.375, 2.5, 1.0 } } }
    assert.are.same({ "ok", "failed", "ok" }, st:get("status"))
    assert.matches("hyd.system: actuator.rod = 2.5", st.rows[2].message, 1, true)
    assert.is_number(st.rows[3].xg_max)
  end)

  it("takes valve.tau in place of the preset's bandwidth", function()
    local st = study { vary = { ["valve.tau"] = { 1 / (2 * math.pi * 25) } }, outputs = { x = "final:x" } }
    local r = hyd.system(base):simulate{ command = case1.command, t_end = 1, output_dt = 2e-3 }
    assert.are.equal("ok", st.rows[1].status)
    assert.is_near(r:get("x")[#r:get("x")], st.rows[1].x, 1e-9)
  end)

  it("runs a Lua function command on one worker, in the calling thread, and says so", function()
    local fn = function(t) return (t >= 0.2 and t < 0.7) and 0.3 or 0 end
    local st = study { vary = { ["accumulator.volume"] = { 2, 5 } }, command = fn, workers = 4,
                       outputs = { x = "final:x" } }
    assert.are.equal(1, st.workers)
    assert.matches("Lua function", st.note)
    local p = hyd.params.copy(base)
    p.accumulator.volume = 5
    local run = hyd.system(p):simulate{ command = fn, t_end = 1, output_dt = 2e-3 }
    assert.are.equal(run:get("x")[#run:get("x")], st.rows[2].x)
    -- an error in the function fails the rows, not the sweep
    local bad = study { vary = { ["accumulator.volume"] = { 2, 5 } }, outputs = { x = "final:x" },
                        command = function(t) if t > 0.5 then error("boom") end return 0 end }
    assert.are.same({ "failed", "failed" }, bad:get("status"))
    assert.matches("command function failed at t = .*boom", bad.rows[1].message)
    -- its traceback spans lines: quoted in the CSV, read back whole
    local _, path = csv_of(bad)
    assert.are.equal(bad.rows[1].message, sweep.read_csv(path).rows[1].message)
    assert.matches("\n", bad.rows[1].message)
  end)

  it("shares every kind of signal between the workers (rate_limit, sine, table ...)", function()
    local sig = (case1.command:rate_limit(20) + S.sine{ amp = 0.02, freq_hz = 8, t0 = 0.1 }):clamp(-1, 1)
    local st = study { vary = { ["accumulator.volume"] = { 2, 5, 7, 9 } }, command = sig, workers = 2,
                       outputs = { x = "final:x", xg = "max:xg" } }
    assert.are.equal(2, st.workers)
    assert.is_nil(st.note)
    local p = hyd.params.copy(base)
    p.accumulator.volume = 5
    local run = hyd.system(p):simulate{ command = sig, t_end = 1, output_dt = 2e-3 }
    assert.are.equal(run:get("x")[#run:get("x")], st.rows[2].x)
    assert.are.equal(run:max("xg"), st.rows[2].xg)
  end)

  it("writes a CSV of `name [unit]` fields, atomically, that reads back", function()
    local st = study { vary = { ["actuator.rod"] = { 1.375, 2.5 } }, outputs = { xg = "max:xg", t = "tmax:xg" } }
    local text, path = csv_of(st)
    local head = text:match("^[^\n]*")
    assert.are.equal("i [-],actuator.rod [in],t [s],xg [g],status [-],message [-]", head)
    assert.matches('\n2,2.5,,,failed,"?hyd.system: actuator.rod', text)
    local dir = path:match("^(.*)/")
    for name in require("lfs").dir(dir) do assert.is_nil(name:find("tmp")) end
    local back = sweep.read_csv(path)
    assert.are.equal(st.rows[1].xg, back.rows[1].xg)
    assert.are.equal(st.rows[2].message, back.rows[2].message)
    assert.are.equal("g", back:unit("xg"))
    local ok, err = st:write_csv(dir .. "/no/such/dir.csv")
    assert.is_nil(ok)
    assert.matches("/no/such/dir.csv: No such file or directory", err, 1, true)
  end)

  it("is a run-like table for hyd.plot: columns, get, unit, where, values", function()
    local st = study { vary = vary, outputs = { xg = "max:xg" } }
    local one = st:where { ["accumulator.volume"] = 5 }
    assert.are.equal(3, #one)
    assert.are.same({ 10, 25, 100 }, one:get("valve.bandwidth_hz"))
    assert.are.same({ 1, 5 }, st:values("accumulator.volume"))
    assert.are.equal("Hz", st:unit("valve.bandwidth_hz"))
    assert.has_error(function() st:get("nope") end, "study:get: unknown column \"nope\" (see study:columns())")
  end)

  it("rejects misuse before any run, naming the problem", function()
    local function err(o)
      local ok, msg = pcall(study, o)
      assert.is_false(ok)
      return msg
    end
    assert.matches("did you mean valve.bandwidth_hz", err { vary = { ["valve.bandwith_hz"] = { 1 } } }, 1, true)
    assert.matches("unknown column \"xq\"", err { outputs = { a = "max:xq" } }, 1, true)
    assert.matches("unknown reduction \"median\"", err { outputs = { a = "median:x" } }, 1, true)
    assert.matches("after t_end", err { outputs = { a = "at:2:x" } }, 1, true)
    assert.matches("hyd.sweep: unknown option 'vari'; did you mean vary?", err { vari = {} }, 1, true)
    assert.matches("shard", err { shard = { 3, 2 } })
    assert.matches("zip", err { vary = { ["valve.bandwidth_hz"] = { 1, 2 }, ["accumulator.volume"] = { 1 } }, zip = true })
    assert.matches("solver: method", err { solver = { method = "euler" } })
    assert.matches("name is taken", err { outputs = { status = "max:x" } })
    assert.matches("max_steps must be an integer", err { solver = { max_steps = 0.5 } })
    assert.matches("max_events must be an integer", err { solver = { max_events = 1e30 } })
    assert.matches("workers", err { workers = 0 })
    -- the error points at the caller's line
    local ok, msg = pcall(function() sweep { command = 0, outputs = { a = "max:nope" } } end)
    assert.is_false(ok)
    assert.matches("sweep_spec.lua:%d+:", msg)
  end)
end)

describe("hyd.montecarlo", function()
  local draw = { ["fluid.bulk_modulus"] = sweep.dist.normal(1e5, 1e4),
                 ["actuator.viscous"] = sweep.dist.uniform(30, 70),
                 ["accumulator.volume"] = sweep.dist.lognormal(math.log(5), 0.3) }
  local function mc(o)
    local opts = { params = base, samples = 12, seed = 7, draw = draw, command = case1.command,
                   t_end = 1, output_dt = 2e-3, outputs = { xg = "max:xg", x = "final:x" }, progress = false }
    for k, v in pairs(o) do opts[k] = v end
    return sweep.montecarlo(opts)
  end

  it("is reproducible with a seed and independent of workers and shards", function()
    local a = csv_of(mc { workers = 1 })
    assert.are.equal(a, csv_of(mc { workers = 2 }))
    assert.are.equal(a, csv_of(mc { workers = 4, chunk = 3 }))
    assert.are_not.equal(a, csv_of(mc { seed = 8 }))
    local paths = {}
    for k = 1, 2 do paths[k] = select(2, csv_of(mc { shard = { k, 2 } })) end
    assert.are.equal(a, csv_of(sweep.merge(paths)))
  end)

  it("draws from the distributions asked for, and rows equal single runs", function()
    local st = mc { samples = 200, outputs = {} }
    local v, b = st:get("actuator.viscous"), st:get("fluid.bulk_modulus")
    local sum = 0
    for k = 1, #v do
      assert.is_true(v[k] >= 30 and v[k] < 70)
      sum = sum + b[k]
    end
    assert.is_near(1e5, sum / #b, 3e3)           -- 200 draws: sd of the mean 707
    local small = mc { samples = 2 }
    local r = small.rows[2]
    local p = hyd.params.copy(base)
    p.fluid.bulk_modulus, p.actuator.viscous = r["fluid.bulk_modulus"], r["actuator.viscous"]
    p.accumulator.volume = r["accumulator.volume"]
    local run = hyd.system(p):simulate{ command = case1.command, t_end = 1, output_dt = 2e-3 }
    assert.are.equal(run:max("xg"), r.xg)
  end)

  it("has a counter-based uniform in (0, 1) and checks its distributions", function()
    local u = sweep.uniform01(1, 1, 1, 0)
    assert.is_true(u > 0 and u < 1)
    assert.are.equal(u, sweep.uniform01(1, 1, 1, 0))
    assert.are_not.equal(u, sweep.uniform01(1, 2, 1, 0))
    assert.has_error(function() sweep.dist.uniform(2, 1) end)
    assert.has_error(function() sweep.dist.normal(0, -1) end)
    assert.has_error(function() mc { draw = { ["fluid.bulk"] = sweep.dist.normal(1, 1) } } end)
    assert.has_error(function() mc { draw = { ["fluid.bulk_modulus"] = 5 } } end)
  end)
end)

describe("hyd.sweep.args", function()
  it("parses --shard K/N, --workers, --out, --no-plot, --merge", function()
    local o = sweep.args { "--shard", "2/4", "--workers=3", "--out", "o", "--no-plot" }
    assert.are.same({ 2, 4 }, o.shard)
    assert.are.equal(3, o.workers)
    assert.are.equal("o", o.out)
    assert.is_false(o.plot)
    assert.are.same({ "a.csv", "b.csv" }, sweep.args({ "--merge", "a.csv", "b.csv" }).merge)
    assert.has_error(function() sweep.args { "--shard", "5/4" } end, "--shard: expected K/N with 1 <= K <= N, got 5/4")
    assert.has_error(function() sweep.args { "--bogus" } end)
    assert.has_error(function() sweep.args { "--workrs", "2" } end,
      "unknown option '--workrs'; did you mean --workers? (" .. sweep.USAGE .. ")")
    assert.are.equal("out/s.shard-2-of-4.csv", sweep.shard_path("out/s.csv", { 2, 4 }))
  end)
end)

describe("scripts/valve_study.lua", function()
  local script = helpers.path("scripts/valve_study.lua")
  local function slurp(p)
    local f = assert(io.open(p, "rb"))
    local s = f:read("a")
    f:close()
    return s
  end

  it("writes the study, and its shards merge back into the same file", function()
    local dir = helpers.tmpdir()
    local r = helpers.hydlua({ script, "--no-plot", "--workers", "2" }, { cwd = dir })
    assert.are.equal(0, r.code, r.stderr)
    assert.matches("100 Hz", r.stdout)
    local whole = slurp(dir .. "/out/valve_study.csv")
    assert.matches("^i %[%-%],accumulator.volume %[gal%],valve.bandwidth_hz %[Hz%]", whole)
    assert.are.equal(17, select(2, whole:gsub("\n", "")))
    for k = 1, 3 do
      local s = helpers.hydlua({ script, "--shard", k .. "/3", "--out", "parts" }, { cwd = dir })
      assert.are.equal(0, s.code, s.stderr)
      assert.matches("shard " .. k .. "/3", s.stdout)
    end
    local m = helpers.hydlua({ script, "--no-plot", "--out", "merged", "--merge",
      "parts/valve_study.shard-3-of-3.csv", "parts/valve_study.shard-1-of-3.csv",
      "parts/valve_study.shard-2-of-3.csv" }, { cwd = dir })
    assert.are.equal(0, m.code, m.stderr)
    assert.are.equal(whole, slurp(dir .. "/merged/valve_study.csv"))
    local bad = helpers.hydlua({ script, "--no-plot", "--merge", "parts/valve_study.shard-1-of-3.csv" }, { cwd = dir })
    assert.are_not.equal(0, bad.code)
    assert.matches("shards 2/3, 3/3 of study %x+ are missing: 10 of 16 rows absent, i = 2, 3,", bad.stderr)
  end)
end)
