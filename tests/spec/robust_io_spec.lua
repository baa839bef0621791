-- robust_io_spec.lua: files are written atomically (a temporary file beside the
-- target, renamed over it), an unwritable path is an error naming the path, a
-- failure leaves no temporary file and an existing file untouched.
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

local function refuses_path(path, ...)
  local ok, err = pcall(run.write_csv, run, path, ...)
  assert.is_false(ok)
  assert.matches("run:write_csv", err)
  assert.is_truthy(err:find("'" .. path .. "'", 1, true), "message does not name the path: " .. err)
  return err
end

describe("run:write_csv", function()
  it("is an error naming the path when the directory is missing", function()
    local dir = helpers.tmpdir()
    local err = refuses_path(dir .. "/no/such/dir/out.csv")
    assert.matches("No such file or directory", err)
    assert.are.same({}, listing(dir))
  end)

  it("is an error naming the path below a regular file", function()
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

  it("refuses an empty path or one with a NUL byte", function()
    assert.has_error(function() run:write_csv("") end)
    local dir = helpers.tmpdir()
    assert.has_error(function() run:write_csv(dir .. "/a\0b.csv") end)
    assert.are.same({}, listing(dir))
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

  it("write_bode_csv names an unwritable path and leaves no temp file", function()
    local lin = hyd.system(hyd.presets.tm101644()):linearize { x = 8.5 }
    local bode = lin:bode { 1, 10 }
    local dir = helpers.tmpdir()
    local path = dir .. "/missing/bode.csv"
    local ok, err = pcall(hyd.linear.write_bode_csv, bode, path)
    assert.is_false(ok)
    assert.is_truthy(err:find(path, 1, true))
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
