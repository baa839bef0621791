-- bytecode_spec.lua: hydlua of the build tree loads hyd's modules from the build's
-- bytecode (src/lua/hydlua.c, search_bytecode; CMakeLists.txt compiles it with
-- luac): what it loads is exactly the current source compiled, under the source's
-- own chunk name, and a module whose bytecode's time is not its source's (an edit,
-- or a file put back with an older time), or that is not hyd's, is left to Lua's
-- searcher.
local helpers = require("helpers")
local lfs = require("lfs")

-- In a child hydlua: for each module, "name same|differs|none" from the searcher
-- before Lua's (package.searchers[2]) against loadfile of the source's path.
local PROBE = [[
local search = package.searchers[2]
for name in (...):gmatch("%S+") do
  local f, path = search(name)
  local verdict = "none"
  if type(f) == "function" then
    local src = assert(loadfile(path))
    verdict = string.dump(f) == string.dump(src) and debug.getinfo(f, "S").source == "@" .. path
      and "same" or "differs"
  end
  print(name .. " " .. verdict)
end
]]

local function probe(names)
  local script = helpers.tmpdir() .. "/probe.lua"
  helpers.write(script, PROBE)
  local r = helpers.hydlua({ script, table.concat(names, " ") })
  assert.are.equal(0, r.code, r.stderr)
  local out = {}
  for name, verdict in r.stdout:gmatch("(%S+) (%S+)") do out[name] = verdict end
  return out
end

local function modules()
  local names = {}
  for f in lfs.dir(helpers.path("lua/hyd")) do
    local m = f:match("^(.+)%.lua$")
    if m then names[#names + 1] = m == "init" and "hyd" or "hyd." .. m end
  end
  table.sort(names)
  return names
end

local luac_dir = helpers.root .. "/build/luac/hyd"

describe("hydlua's bytecode of the source tree", function()
  -- Only in the suite that hydlua runs (hyd.core preloaded): both suites probe the
  -- same child hydlua, and the second case retimes the shared build/luac file, so
  -- ctest -j2 running spec.lua5.4 beside spec.hydlua raced on it.
  local have = lfs.attributes(luac_dir, "mode") == "directory"
      and helpers.HYDLUA == helpers.root .. "/build/hydlua" and package.preload["hyd.core"] ~= nil

  it("loads every hyd module from bytecode identical to its source, under the source's name", function()
    if not have then return pending("no build/luac (no luac5.4), another hydlua, or not the hydlua suite") end
    local names = modules()
    assert.is_true(#names > 0)
    local got = probe(names)
    for _, name in ipairs(names) do assert.are.equal("same", got[name], name) end
  end)

  it("leaves other modules, and a module whose bytecode's time is not its source's, to Lua", function()
    if not have then return pending("no build/luac (no luac5.4), another hydlua, or not the hydlua suite") end
    local bc = luac_dir .. "/figures.luac"
    local src = helpers.path("lua/hyd/figures.lua")
    local got = {}
    for _, when in ipairs { "-d@1000000000", "-d@4000000000" } do   -- older, newer
      assert(helpers.run({ "touch", when, bc }).code == 0)
      local ok, res = pcall(probe, { "hyd.figures", "hyd.signal", "lfs", "helpers" })
      assert(ok, res)
      got[when] = res
    end
    assert(helpers.run({ "touch", "-r", src, bc }).code == 0)   -- as the build left it
    for _, res in pairs(got) do
      assert.are.equal("none", res["hyd.figures"])
      assert.are.equal("same", res["hyd.signal"])
      assert.are.equal("none", res["lfs"])
      assert.are.equal("none", res["helpers"])
    end
    assert.are.equal("same", probe({ "hyd.figures" })["hyd.figures"])
  end)
end)
