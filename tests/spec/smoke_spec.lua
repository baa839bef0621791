-- smoke_spec.lua: the module loads (under lua5.4 and under hydlua, as ctest
-- runs this file twice) and the hydlua host behaves like lua on the basics.
local helpers = require "helpers"

describe("require 'hyd'", function()
  it("returns the module table", function()
    assert.is_table(require "hyd")
  end)

  it("loads the C core as hyd.core", function()
    require "hyd"
    assert.is_not_nil(package.loaded["hyd.core"])
  end)
end)

describe("hydlua", function()
  -- No LUA_PATH/LUA_CPATH: the host must find hyd on its own.
  local function bare(args)
    local argv = { "env", "-u", "LUA_PATH", "-u", "LUA_CPATH",
                   "-u", "LUA_PATH_5_4", "-u", "LUA_CPATH_5_4", helpers.HYDLUA }
    for _, a in ipairs(args) do argv[#argv + 1] = a end
    return helpers.run(argv)
  end

  it("requires hyd with no environment set, hyd.core preloaded", function()
    local r = bare { "-e", "local h = require 'hyd'; io.write(type(h), ' ', "
                     .. "type(package.preload['hyd.core']), ' ', "
                     .. "type(package.loaded['hyd.core']))" }
    assert.are.equal("", r.stderr)
    assert.are.equal(0, r.code)
    assert.are.equal("table function table", r.stdout)
  end)

  it("prints its version and Lua's with --version", function()
    local r = bare { "--version" }
    assert.are.equal(0, r.code)
    assert.matches("^hydlua %d+%.%d+%.%d+ %(Lua 5%.4", r.stdout)
  end)

  it("sets arg as lua does and runs a script from stdin", function()
    local r = bare { "-", "a", "b" }   -- stdin is empty: nothing runs
    assert.are.equal(0, r.code)
    r = helpers.hydlua({ "-", "x", "y" },
      { stdin = "io.write(#arg, ' ', arg[0], ' ', arg[1], ' ', arg[2])" })
    assert.are.equal(0, r.code)
    assert.are.equal("2 - x y", r.stdout)
  end)

  it("fails with status 1 and a 'hydlua:' message on error", function()
    local r = bare { "-e", "error('boom')" }
    assert.are.equal(1, r.code)
    assert.matches("^hydlua: %(command line%):1: boom\n", r.stderr)
    r = bare { "no/such/script.lua" }
    assert.are.equal(1, r.code)
    assert.matches("^hydlua: cannot open no/such/script.lua", r.stderr)
    r = bare { "--bogus" }
    assert.are.equal(1, r.code)
    assert.matches("unrecognized option '%-%-bogus'", r.stderr)
  end)
end)

describe("helpers", function()
  it("provides assert.is.near and assert.is.rel_near", function()
    assert.is.near(1.0, 1.0 + 1e-12, 1e-9)
    assert.is_not.near(1.0, 1.1, 1e-3)
    assert.is.rel_near(1000, 1000.5, 1e-3)
    assert.is_not.rel_near(1000, 1002, 1e-3)
  end)

  it("makes fresh scratch directories", function()
    local a, b = helpers.tmpdir(), helpers.tmpdir()
    assert.are_not.equal(a, b)
    local f = assert(io.open(a .. "/x", "w"))
    f:close()
    helpers.rmtree(a)
    assert.is_nil(io.open(a .. "/x"))
  end)
end)
