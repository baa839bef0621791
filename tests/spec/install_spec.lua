-- install_spec: `cmake --install` puts the scenario scripts where Debian puts a
-- package's examples (share/doc/hydlua/examples) with the docs beside them, and an
-- installed example runs with the installed hydlua from any directory (issue 18:
-- "examples and docs are not installed").
local helpers = require "helpers"
local lfs = require "lfs"

describe("cmake --install", function()
  local prefix
  setup(function()
    prefix = helpers.tmpdir()
    local build = helpers.HYDLUA:match("^(.*)/[^/]+$")
    local r = helpers.run { "cmake", "--install", build, "--prefix", prefix }
    assert.are.equal(0, r.code, r.stderr)
  end)

  it("installs every scenario script as an example, and the docs", function()
    local n = 0
    for f in lfs.dir(helpers.path("scripts")) do
      if f:match("%.lua$") then
        n = n + 1
        assert.are.equal(helpers.read(helpers.path("scripts/" .. f)),
          helpers.read(prefix .. "/share/doc/hydlua/examples/" .. f), f)
      end
    end
    assert.is_true(n >= 3)
    for _, f in ipairs { "README.md", "docs/MODEL.md", "docs/EXTENDING.md" } do
      assert.are.equal(helpers.read(helpers.path(f)),
        helpers.read(prefix .. "/share/doc/hydlua/" .. f:match("[^/]+$")), f)
    end
  end)

  it("runs an installed example with the installed hydlua outside the tree", function()
    local cwd = helpers.tmpdir()
    local r = helpers.run({ "env", "-u", "LUA_PATH", "-u", "LUA_CPATH", "-u", "LUA_PATH_5_4",
      "-u", "LUA_CPATH_5_4", prefix .. "/bin/hydlua",
      prefix .. "/share/doc/hydlua/examples/case2.lua", "--no-plot", "--out", cwd }, { cwd = cwd })
    assert.are.equal(0, r.code, r.stderr)
    assert.truthy(r.stdout:find("7.4004", 1, true), r.stdout)
    assert.truthy(lfs.attributes(cwd .. "/case2.csv"), "no case2.csv in " .. cwd)
  end)
end)
