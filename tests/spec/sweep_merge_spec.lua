-- sweep_merge_spec.lua: hyd.sweep.merge counts (issue 12 item 4). Each shard
-- records its slice K/N, the study's row count and a digest of the study's
-- definition in its i column's unit; merge refuses a set with a shard left out,
-- a cut shard, a shard given twice and shards of two studies, naming the rows;
-- a complete set merges to the unsharded CSV byte for byte (also sweep_spec).
local hyd = require "hyd"
local sweep = require "hyd.sweep"
local helpers = require "helpers"

local case1 = hyd.presets.tm101644_cases()[1]
-- 24 short runs: 8 shards of 3 rows each
local VARY = { { "valve.bandwidth_hz", { 15, 20, 25, 30, 35, 40 } }, { "accumulator.volume", { 40, 60, 80, 100 } } }

local function study(o)
  if o.command == false then o.command = nil else o.command = o.command or case1.command end
  o.t_end = o.t_end or 0.3
  o.output_dt = o.output_dt or 0.01
  o.outputs = o.outputs or { xmax = "max:x" }
  o.vary = o.vary or VARY
  o.workers = 1
  o.progress = false
  return sweep(o)
end

local function read(path) return helpers.read(path) end
local write = helpers.write

local function merge_err(paths)
  local ok, err = pcall(sweep.merge, paths)
  assert.is_false(ok, "merge accepted the set")
  return tostring(err)
end

describe("hyd.sweep.merge", function()
  local dir, whole, paths
  setup(function()
    dir = helpers.tmpdir()
    whole = dir .. "/whole.csv"
    assert(study({}):write_csv(whole))
    paths = {}
    for k = 1, 8 do
      paths[k] = dir .. ("/s.shard-%d-of-8.csv"):format(k)
      assert(study({ shard = { k, 8 } }):write_csv(paths[k]))
    end
  end)

  it("records slice, row count and study digest in each shard's header", function()
    local head = read(paths[3]):match("^[^\n]*")
    assert.matches("^i %[shard 3/8; 24 rows; study %x+%],", head)
    -- the unsharded study keeps the plain unit
    assert.matches("^i %[%-%],", read(whole))
  end)

  it("merges a complete set (any order) into the unsharded CSV, byte for byte", function()
    local out = dir .. "/merged.csv"
    local shuffled = { paths[5], paths[2], paths[8], paths[1], paths[7], paths[3], paths[6], paths[4] }
    local st = sweep.merge(shuffled, out)
    assert.are.equal(24, #st)
    assert.are.equal(read(whole), read(out))
  end)

  it("refuses a set with one shard of 8 deleted, naming its rows", function()
    local set = {}
    for k = 1, 8 do if k ~= 5 then set[#set + 1] = paths[k] end end
    local err = merge_err(set)
    assert.matches("shard 5/8 of study %x+ is missing: 3 of 24 rows absent, i = 5, 13, 21", err)
  end)

  it("refuses a shard with its last rows cut off, naming them", function()
    local cut = dir .. "/s.shard-2-of-8.cut.csv"
    local s = read(paths[2])
    write(cut, s:match("^(.-\n.-\n)"))              -- the header and the first row only
    local set = { table.unpack(paths) }
    set[2] = cut
    local err = merge_err(set)
    assert.matches("lacks 2 of its 3 rows: i = 10, 18 %(a cut or unfinished file%?%)", err)
    -- a file cut to its header alone still says which shard it was
    write(cut, s:match("^(.-\n)"))
    assert.matches("shard 2/8%) lacks 3 of its 3 rows: i = 2, 10, 18", merge_err(set))
  end)

  it("refuses shards of two different studies, and a shard given twice", function()
    local other = dir .. "/other.shard-4-of-8.csv"
    assert(study({ shard = { 4, 8 }, t_end = 0.25 }):write_csv(other))
    local set = { table.unpack(paths) }
    set[4] = other
    assert.matches("are not shards of one study", merge_err(set))
    -- a different slicing of the same study is mixed too
    local three = dir .. "/s.shard-1-of-3.csv"
    assert(study({ shard = { 1, 3 } }):write_csv(three))
    set = { table.unpack(paths) }
    set[1] = three
    assert.matches("are not shards of one study", merge_err(set))
    set = { table.unpack(paths) }
    set[8] = paths[7]
    assert.matches("shard 7/8 is given twice", merge_err(set))
  end)

  it("refuses a file that is not a shard, and rows a shard does not own", function()
    assert.matches("is not a shard", merge_err({ whole }))
    local bad = dir .. "/bad.shard-1-of-8.csv"
    write(bad, read(paths[1]):gsub("\n1,", "\n2,", 1))   -- row 1 relabelled as row 2
    local set = { table.unpack(paths) }
    set[1] = bad
    assert.matches("holds row i = 2, which is not its own", merge_err(set))
  end)

  it("digests the definition: same options, same digest; any change, another", function()
    local function digest(o) return study(o).digest end
    assert.are.equal(digest({}), digest({}))
    assert.are_not.equal(digest({}), digest({ t_end = 0.31 }))
    assert.are_not.equal(digest({}), digest({ outputs = { xmax = "max:xg" } }))
    assert.are_not.equal(digest({}), digest({ vary = { { "valve.bandwidth_hz", { 15, 20 } } } }))
    -- every input that changes the rows: two loads, two gains, two axes' commands
    local one = { { "valve.bandwidth_hz", { 15 } } }
    assert.are_not.equal(digest({ vary = one }), digest({ vary = one, load_force = 100 }))
    assert.are_not.equal(digest({ vary = one, load_force = 100 }), digest({ vary = one, load_force = 200 }))
    local ref = 0.5 + hyd.signal.step(0.01)
    local function loop(kp) return { vary = one, reference = ref, command = false, controller = hyd.controller.pid{ kp = kp } } end
    assert.are_not.equal(digest(loop(1)), digest(loop(2)))
    local P = hyd.presets.tm101644()
    local two = hyd.merge(P, { axes = { { name = "a1" }, { name = "a2" } } })
    local function axes(o)
      o.params, o.vary, o.outputs = two, { { "axes.a1.valve.bandwidth_hz", { 15 } } }, { x = "max:a1.x" }
      return o
    end
    local cmd = case1.command
    assert.are_not.equal(digest(axes({ command = { a1 = cmd } })), digest(axes({ command = { a2 = cmd } })))
    assert.are_not.equal(digest(axes({ command = { a1 = cmd }, load_force = { a1 = 50 } })),
      digest(axes({ command = { a1 = cmd }, load_force = { a2 = 50 } })))
    -- a selection of a shard is not that shard: it writes no shard record
    local part = study({ shard = { 1, 8 } }):where(function(r) return r.i == 1 end)
    local p = dir .. "/part.csv"
    assert(part:write_csv(p))
    assert.matches("^i %[%-%],", read(p))
  end)
end)
