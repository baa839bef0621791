-- helpers.lua: shared by the busted specs; busted loads it first (--helper,
-- .busted) and specs get the same table from `require "helpers"`.
--
-- How specs run (ctest and .busted agree):
--   * the working directory is the source root, so a spec may name
--     "scripts/case2.lua"; helpers.path("scripts/case2.lua") gives it absolute.
--     Specs never write there: anything written goes under helpers.tmpdir().
--   * env HYD_ROOT = source root, HYDLUA = this build's hydlua binary
--     (defaults: the working directory and ./build/hydlua).
--   * `require "hyd"` resolves through package.path: LUA_PATH/--lpath under
--     lua5.4 (+ LUA_CPATH/--cpath for build/hyd/core.so); hydlua finds both
--     by itself (hyd.core is preloaded).
local assert = require "luassert"
local say = require "say"
local lfs = require "lfs"

local helpers = {}

helpers.root = os.getenv("HYD_ROOT") or lfs.currentdir()
helpers.HYDLUA = os.getenv("HYDLUA") or (helpers.root .. "/build/hydlua")

-- Absolute path of a file of the source tree.
-- f(...) raises an error whose text contains fragment (plain); returns it.
function helpers.raises(fragment, f, ...)
  local ok, err = pcall(f, ...)
  assert.is_false(ok, "expected an error containing " .. fragment)
  assert.truthy(tostring(err):find(fragment, 1, true), tostring(err))
  return err
end

-- A shallow copy of the option table o with o[k] = v (a refusal's one bad key).
function helpers.with(o, k, v)
  local t = {}
  for key, val in pairs(o) do t[key] = val end
  t[k] = v
  return t
end

-- The largest |a - b| over column name of two runs with the same rows.
function helpers.maxdiff(a, b, name)
  local A, B = a:get(name), b:get(name)
  assert.are.equal(#A, #B)
  local m = 0
  for i = 1, #A do m = math.max(m, math.abs(A[i] - B[i])) end
  return m
end

function helpers.path(rel)
  return helpers.root .. "/" .. rel
end

-- --- assertions ----------------------------------------------------------------

local function has_assertion(name)
  return (pcall(function() return assert.is[name] end))
end

-- assert.is.near(expected, actual, tol): |actual - expected| <= tol.
-- luassert >= 1.8 has it; register it only when missing.
if not has_assertion("near") then
  local function near(_, args)
    local e, a, tol = args[1], args[2], args[3]
    assert(type(e) == "number" and type(a) == "number" and type(tol) == "number",
      "near expects (expected, actual, tolerance) numbers")
    return math.abs(a - e) <= tol
  end
  say:set("assertion.near.positive",
    "Expected %s and %s to differ by no more than %s")
  say:set("assertion.near.negative",
    "Expected %s and %s to differ by more than %s")
  assert:register("assertion", "near", near,
    "assertion.near.positive", "assertion.near.negative")
end

-- assert.is.rel_near(expected, actual, rtol): |actual - expected| <= rtol*|expected|.
local function rel_near(_, args)
  local e, a, rtol = args[1], args[2], args[3]
  assert(type(e) == "number" and type(a) == "number" and type(rtol) == "number",
    "rel_near expects (expected, actual, rtol) numbers")
  return math.abs(a - e) <= rtol * math.abs(e)
end
say:set("assertion.rel_near.positive",
  "Expected %s and %s to agree within relative tolerance %s")
say:set("assertion.rel_near.negative",
  "Expected %s and %s to differ by more than relative tolerance %s")
assert:register("assertion", "rel_near", rel_near,
  "assertion.rel_near.positive", "assertion.rel_near.negative")

-- --- scratch directories -----------------------------------------------------------

local made = {}

-- Removes path and everything below it; missing is fine.
function helpers.rmtree(path)
  local attr = lfs.symlinkattributes(path)
  if not attr then return end
  if attr.mode == "directory" then
    for entry in lfs.dir(path) do
      if entry ~= "." and entry ~= ".." then helpers.rmtree(path .. "/" .. entry) end
    end
    assert(lfs.rmdir(path))
  else
    assert(os.remove(path))
  end
end

-- A new empty directory; all are removed when the Lua state closes (busted
-- exits with os.exit(code, true)), unless HYD_KEEP_TMP is set.
function helpers.tmpdir()
  local name = os.tmpname()   -- creates an empty file: take its unique name
  os.remove(name)
  assert(lfs.mkdir(name))
  made[#made + 1] = name
  return name
end

helpers._cleanup = setmetatable({}, { __gc = function()
  if os.getenv("HYD_KEEP_TMP") then return end
  for _, d in ipairs(made) do pcall(helpers.rmtree, d) end
end })

-- --- running programs -------------------------------------------------------------

local function quote(s)
  return "'" .. tostring(s):gsub("'", [['\'']]) .. "'"
end
helpers.quote = quote

local function slurp(path)
  local f = assert(io.open(path, "rb"))
  local s = f:read("a")
  f:close()
  return s
end

-- Runs argv (a list of strings) with the shell; opts.cwd is the working
-- directory (default: a new tmpdir), opts.stdin a string fed to stdin
-- (default: none). Returns { code = exit status, stdout = ..., stderr = ...,
-- cwd = the directory it ran in }.
function helpers.run(argv, opts)
  opts = opts or {}
  local cwd = opts.cwd or helpers.tmpdir()
  local cap = helpers.tmpdir()
  local parts = {}
  for i, a in ipairs(argv) do parts[i] = quote(a) end
  local input = "/dev/null"
  if opts.stdin then
    input = cap .. "/stdin"
    local f = assert(io.open(input, "wb"))
    f:write(opts.stdin)
    f:close()
  end
  local cmd = ("cd %s && %s <%s >%s 2>%s"):format(quote(cwd), table.concat(parts, " "),
    quote(input), quote(cap .. "/stdout"), quote(cap .. "/stderr"))
  local ok, how, code = os.execute(cmd)
  if how == "signal" then code = 128 + code end
  local r = { code = ok and 0 or code, stdout = slurp(cap .. "/stdout"),
              stderr = slurp(cap .. "/stderr"), cwd = cwd }
  helpers.rmtree(cap)
  return r
end

-- helpers.rng(seed): a small seeded generator (xorshift64) of numbers in [0, 1), the
-- same on every run whatever math.random's state.
function helpers.rng(seed)
  local x = seed
  return function()
    x = x ~ (x << 13); x = x ~ (x >> 7); x = x ~ (x << 17)
    return (x >> 11) * 2.0 ^ -53
  end
end

-- helpers.read(path): the whole file (binary-safe); raises when it cannot be read.
helpers.read = slurp

-- helpers.write(path, s): writes s as the whole file (binary); raises on failure.
function helpers.write(path, s)
  local f = assert(io.open(path, "wb"))
  assert(f:write(s))
  assert(f:close())
end

-- helpers.hydlua({ "-e", "print(1)" } [, opts]): helpers.run with this build's hydlua.
function helpers.hydlua(args, opts)
  local argv = { helpers.HYDLUA }
  for _, a in ipairs(args) do argv[#argv + 1] = a end
  return helpers.run(argv, opts)
end

package.loaded.helpers = helpers
return helpers
