-- robust_io_spec.lua: files are written atomically (a temporary file beside the
-- target, renamed over it), an unwritable path gives nil and a message naming the
-- path, a failure leaves no temporary file and an existing file untouched; links
-- stay links, devices and FIFOs are written directly (src/lua/atomic_write.c).
--
-- CI runs as root, where permission bits do not stop a write: the unwritable
-- paths here are ones no user can write (a missing directory, a path below a
-- regular file, a directory as the target). The read-only directory case runs
-- only when the directory really refuses us (not as root).
local hyd = require "hyd"
local helpers = require "helpers"
local lfs = require "lfs"
local S = hyd.signal

local run = hyd.system(hyd.presets.tm101644()):simulate {
  command = 0.3 * (S.step(0.2) - S.step(0.7)), t_end = 0.3, output_dt = 1e-2 }

local slurp = helpers.read

local function spit(path, s)
  local f = assert(io.open(path, "wb"))
  f:write(s)
  f:close()
end

-- Names in dir (without . and ..), sorted.
local function listing(dir)
  local t = {}
  for e in lfs.dir(dir) do if e ~= "." and e ~= ".." then t[#t + 1] = e end end
  table.sort(t)
  return t
end

-- An I/O failure is nil, "path: reason", errno (the nil-plus-message convention).
local function refuses_path(path, ...)
  local ok, err, code = run:write_csv(path, ...)
  assert.is_nil(ok)
  assert.is_truthy(err:find(path .. ": ", 1, true), "message does not name the path: " .. err)
  assert.is_true(math.type(code) == "integer" and code > 0)
  return err
end

describe("run:write_csv", function()
  it("returns nil and a message naming the path when the directory is missing", function()
    local dir = helpers.tmpdir()
    local err = refuses_path(dir .. "/no/such/dir/out.csv")
    assert.matches("No such file or directory", err)
    assert.are.same({}, listing(dir))
  end)

  it("returns nil and a message naming the path below a regular file", function()
    local dir = helpers.tmpdir()
    spit(dir .. "/file", "x")
    refuses_path(dir .. "/file/out.csv")
    assert.are.same({ "file" }, listing(dir))
    assert.are.equal("x", slurp(dir .. "/file"))
  end)

  it("fails on a directory target, leaving it and its contents alone, no temp file", function()
    local dir = helpers.tmpdir()
    assert(lfs.mkdir(dir .. "/out.csv"))
    spit(dir .. "/out.csv/inside", "keep")
    refuses_path(dir .. "/out.csv")
    assert.are.same({ "out.csv" }, listing(dir))
    assert.are.equal("keep", slurp(dir .. "/out.csv/inside"))
  end)

  it("leaves an existing file untouched when it fails, with no temp file", function()
    local dir = helpers.tmpdir()
    local path = dir .. "/out.csv"
    spit(path, "old contents\n")
    assert.has_error(function() run:write_csv(path, { "x", "no_such_column" }) end)
    assert.has_error(function() run:write_csv(path, {}) end)
    assert.are.equal("old contents\n", slurp(path))
    assert.are.same({ "out.csv" }, listing(dir))
  end)

  it("leaves an existing file untouched in a read-only directory (skipped as root)", function()
    local dir = helpers.tmpdir()
    local path = dir .. "/out.csv"
    spit(path, "old\n")
    assert(os.execute("chmod 555 " .. helpers.quote(dir)))
    local probe = io.open(dir .. "/probe", "w")
    if probe then                       -- root: the bits do not apply; nothing to test
      probe:close()
      os.remove(dir .. "/probe")
    else
      refuses_path(path)
      assert.are.equal("old\n", slurp(path))
      assert.are.same({ "out.csv" }, listing(dir))
    end
    assert(os.execute("chmod 755 " .. helpers.quote(dir)))
  end)

  it("replaces an existing file by rename, never rewriting it in place", function()
    local dir = helpers.tmpdir()
    local path = dir .. "/out.csv"
    spit(path, "old\n")
    assert(lfs.link(path, dir .. "/hardlink"))     -- a second name for the old inode
    assert.is_true(run:write_csv(path))
    assert.are.equal("old\n", slurp(dir .. "/hardlink"))
    assert.matches("^t %[s%],ycmd %[%-%]", slurp(path))
    assert.are.same({ "hardlink", "out.csv" }, listing(dir))
  end)

  it("gives the file the permissions a plain fopen would (0666 & ~umask)", function()
    local dir = helpers.tmpdir()
    local path = dir .. "/out.csv"
    assert.is_true(run:write_csv(path))
    local p = io.popen("umask")
    local mask = tonumber(p:read("l"), 8)
    p:close()
    local want = ""
    for i, ch in ipairs { "r", "w", "x", "r", "w", "x", "r", "w", "x" } do
      local bit = 1 << (9 - i)
      want = want .. ((0x1b6 & ~mask & bit) ~= 0 and ch or "-")   -- 0x1b6 = 0666
    end
    assert.are.equal(want, lfs.attributes(path, "permissions"))
  end)

  it("writes each number as the shortest decimal that reads back exactly", function()
    local dir = helpers.tmpdir()
    local path = dir .. "/out.csv"
    assert.is_true(run:write_csv(path, { "t", "ycmd", "x", "pcap" }))
    local lines, cols = {}, { run:get("t"), run:get("ycmd"), run:get("x"), run:get("pcap") }
    for l in slurp(path):gmatch("[^\n]+") do lines[#lines + 1] = l end
    assert.are.equal(#run + 1, #lines)
    for r = 2, #lines do
      local k = 0
      for field in lines[r]:gmatch("[^,]+") do
        k = k + 1
        local v = cols[k][r - 1]
        assert.are.equal(v, tonumber(field))                    -- reads back exactly
        assert.are.equal(hyd.core.fmt(v), field)                -- the one formatter's text
        local sig = field:gsub("e.*$", ""):gsub("[^%d]", ""):gsub("^0+", "")
        if #sig > 15 then                                       -- and no digit too many
          assert.are_not.equal(v, tonumber(string.format("%.15g", v)))
        end
      end
    end
    assert.are.equal("0.3", lines[#lines]:match("^[^,]*,([^,]*)"))   -- ycmd, not 0.29999999999999999
    assert.are.equal("0.1", hyd.core.fmt(0.1))
    assert.are.equal("0.30000000000000004", hyd.core.fmt(0.1 + 0.2))
    assert.are.equal("3", hyd.core.fmt(3))
    assert.are.equal("nan", hyd.core.fmt(0 / 0))
  end)

  it("refuses an empty path or one with a NUL byte", function()
    assert.has_error(function() run:write_csv("") end)
    local dir = helpers.tmpdir()
    assert.has_error(function() run:write_csv(dir .. "/a\0b.csv") end)
    assert.are.same({}, listing(dir))
  end)
end)

describe("what is at the path", function()
  local csv = (function()
    local dir = helpers.tmpdir()
    assert(run:write_csv(dir .. "/ref.csv"))
    return slurp(dir .. "/ref.csv")
  end)()

  it("a symlink stays a symlink and its target is replaced", function()
    local dir = helpers.tmpdir()
    assert(lfs.mkdir(dir .. "/data"))
    spit(dir .. "/data/out.csv", "old\n")
    assert(lfs.link("data/out.csv", dir .. "/out.csv", true))
    assert.is_true(run:write_csv(dir .. "/out.csv"))
    assert.are.equal("link", lfs.symlinkattributes(dir .. "/out.csv", "mode"))
    assert.are.equal(csv, slurp(dir .. "/data/out.csv"))
    assert.are.same({ "data", "out.csv" }, listing(dir))
    assert.are.same({ "out.csv" }, listing(dir .. "/data"))
  end)

  it("/dev/null stays a character device, directly or through a link", function()
    assert.is_true(run:write_csv("/dev/null"))
    assert.are.equal("char device", lfs.attributes("/dev/null", "mode"))
    local dir = helpers.tmpdir()
    assert(lfs.link("/dev/null", dir .. "/null.csv", true))
    assert.is_true(run:write_csv(dir .. "/null.csv"))
    assert.are.equal("link", lfs.symlinkattributes(dir .. "/null.csv", "mode"))
    assert.are.equal("char device", lfs.attributes("/dev/null", "mode"))
    assert.is_true(hyd.core.write_file("/dev/null", "x"))
  end)

  it("a FIFO is written directly and stays a FIFO", function()
    local dir = helpers.tmpdir()
    local fifo = dir .. "/pipe.csv"
    assert(os.execute("mkfifo " .. helpers.quote(fifo)))
    local reader = io.popen("cat " .. helpers.quote(fifo))   -- opens it for reading
    assert.is_true(run:write_csv(fifo))
    assert.are.equal(csv, reader:read("a"))
    reader:close()
    assert.are.equal("named pipe", lfs.attributes(fifo, "mode"))
    assert.are.same({ "pipe.csv" }, listing(dir))
  end)

  it("cleans a stale temporary file of the same path on the next write", function()
    local dir = helpers.tmpdir()
    spit(dir .. "/out.csv.hydlua-tmp-Stale1", "left by a kill -9")
    spit(dir .. "/other.csv.hydlua-tmp-Stale1", "another path's")
    assert.is_true(run:write_csv(dir .. "/out.csv"))
    assert.are.same({ "other.csv.hydlua-tmp-Stale1", "out.csv" }, listing(dir))
  end)

  it("refuses a path with a NUL byte in every writer, writing nothing", function()
    local dir = helpers.tmpdir()
    local bad = dir .. "/x\0y"
    local st = hyd.sweep { params = hyd.presets.tm101644(), vary = { ["actuator.rod"] = { 1.375 } },
      command = S.step(0.1) * 0.3, t_end = 0.2, output_dt = 1e-2, outputs = { xmax = "max:x" },
      progress = false }
    local lin = hyd.system(hyd.presets.tm101644()):linearize { x = 8.5 }
    local writers = {
      ["run:write_csv"] = function() return run:write_csv(bad) end,
      ["study:write_csv"] = function() return st:write_csv(bad) end,
      ["slice:write_csv"] = function() return run:slice(0, 0.1):write_csv(bad) end,
      ["write_bode_csv"] = function() return hyd.linear.write_bode_csv(lin:bode { 1 }, bad) end,
      ["write_file"] = function() return hyd.core.write_file(bad, "data") end,
      ["mkdir_p"] = function() return hyd.core.mkdir_p(bad) end,
      -- and the readers: io.open would read the file named by the part before the NUL
      ["from_csv"] = function() return S.table.from_csv(bad) end,
      ["read_csv"] = function() return hyd.sweep.read_csv(bad) end,
    }
    spit(dir .. "/x", "t,v\n0,1\n")
    for name, w in pairs(writers) do
      local ok, err = pcall(w)
      assert.is_false(ok, name)
      assert.matches("NUL", err, 1, true)
    end
    assert.are.same({ "x" }, listing(dir))
  end)
end)

describe("other writers", function()
  it("core.mkdir_p names the directory it cannot make", function()
    local dir = helpers.tmpdir()
    spit(dir .. "/file", "x")
    local ok, err = pcall(hyd.core.mkdir_p, dir .. "/file/sub")
    assert.is_false(ok)
    assert.is_truthy(err:find(dir .. "/file", 1, true))
    assert.has_error(function() hyd.core.mkdir_p("") end)
  end)

  it("write_bode_csv returns nil and a message naming an unwritable path, no temp file", function()
    local lin = hyd.system(hyd.presets.tm101644()):linearize { x = 8.5 }
    local bode = lin:bode { 1, 10 }
    local dir = helpers.tmpdir()
    local path = dir .. "/missing/bode.csv"
    local ok, err = hyd.linear.write_bode_csv(bode, path)
    assert.is_nil(ok)
    assert.is_truthy(err:find(path .. ": ", 1, true))
    assert.are.same({}, listing(dir))
  end)

  it("hyd.plot.run returns nil and a message for a missing directory, and keeps an existing figure when gnuplot fails", function()
    local dir = helpers.tmpdir()
    local layout = hyd.figures.tm101644(1)
    local ok, err = hyd.plot.run(run, dir .. "/missing/fig.png", layout)
    assert.is_nil(ok)
    assert.is_truthy(err:find(dir .. "/missing", 1, true))
    local path = dir .. "/fig.png"
    spit(path, "old figure")
    ok, err = hyd.plot.run(run, path, layout, { gnuplot = "false" })
    assert.is_nil(ok)
    assert.is_string(err)
    assert.are.equal("old figure", slurp(path))
    assert.are.same({ "fig.png" }, listing(dir))
  end)

  it("a case script with an unusable --out fails with status 1 naming the path", function()
    local dir = helpers.tmpdir()
    spit(dir .. "/file", "x")
    local r = helpers.hydlua({ helpers.path("scripts/case1.lua"), "--no-plot", "--out", dir .. "/file/out" })
    assert.are.equal(1, r.code)
    assert.matches("^hydlua: ", r.stderr)
    assert.is_truthy(r.stderr:find(dir .. "/file", 1, true))
  end)
end)
