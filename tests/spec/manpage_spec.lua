-- manpage_spec.lua: doc/hydlua.1 (issue 18) lists exactly the options `hydlua
-- --help` prints, with the same words, and `cmake --install` puts it in
-- share/man/man1.
local helpers = require("helpers")

-- Roff of an OPTIONS entry to plain text: "\-" is "-", font escapes go.
local function plain(s)
  s = s:gsub("\\%-", "-"):gsub("\\f[BIRP]", "")
  return s
end

local function man_options()
  local text = helpers.read(helpers.path("doc/hydlua.1"))
  local sec = assert(text:match("\n%.SH OPTIONS\n(.-)\n%.SH "), "no OPTIONS section")
  local out, lines = {}, {}
  for l in sec:gmatch("[^\n]+") do lines[#lines + 1] = l end
  for i, l in ipairs(lines) do
    if l == ".TP" then
      local head, desc = lines[i + 1], lines[i + 2]
      local flag, arg = head:match('^%.BI? (%S+) ?"? ?([^"]*)"?$')
      assert.truthy(flag, head)
      out[#out + 1] = { flag = plain(flag) .. (arg ~= "" and (" " .. arg) or ""), desc = plain(desc) }
    end
  end
  return out
end

local function help_options()
  local r = helpers.hydlua { "--help" }
  assert.are.equal(0, r.code)
  local out = {}
  for l in r.stdout:gmatch("[^\n]+") do
    -- lua.c's layout: the option in columns 3-12, its description from column 13
    if l:match("^  %-") then
      out[#out + 1] = { flag = (l:sub(3, 12):gsub("%s+$", "")), desc = l:sub(13) }
    end
  end
  return out
end

describe("man hydlua", function()
  it("lists the options of hydlua --help, in order, with the same descriptions", function()
    local man, help = man_options(), help_options()
    assert.is_true(#help >= 10)
    local function norm(s) return (s:gsub("'", "")) end
    for i = 1, math.max(#man, #help) do
      assert.truthy(man[i], "missing from the man page: " .. (help[i] and help[i].flag or "?"))
      assert.truthy(help[i], "not in --help: " .. man[i].flag)
      assert.are.equal(help[i].flag, man[i].flag)
      assert.are.equal(norm(help[i].desc), norm(man[i].desc))
    end
  end)

  it("is installed into share/man/man1 by cmake --install", function()
    local prefix = helpers.tmpdir()
    -- the build directory is the one holding the hydlua under test
    local build = helpers.HYDLUA:match("^(.*)/[^/]+$")
    local r = helpers.run { "cmake", "--install", build, "--prefix", prefix }
    assert.are.equal(0, r.code, r.stderr)
    assert.are.equal(helpers.read(helpers.path("doc/hydlua.1")), helpers.read(prefix .. "/share/man/man1/hydlua.1"))
  end)
end)
