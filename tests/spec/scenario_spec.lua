-- scenario_spec.lua: the scenario scripts end to end under hydlua: exit status,
-- the files they write, the summary, and a figure failure that keeps the CSV.
local helpers = require("helpers")

-- Runs hydlua in a scratch directory; returns exit code, stdout, stderr, dir.
local function hydlua(env, args)
  local argv = {}
  if env then argv = { "env", env } end
  argv[#argv + 1] = helpers.HYDLUA
  for a in args:gmatch("%S+") do argv[#argv + 1] = a end
  local r = helpers.run(argv)
  return r.code, r.stdout, r.stderr, r.cwd
end

local function exists(p)
  local f = io.open(p)
  if f then f:close() end
  return f ~= nil
end

describe("scripts/case*.lua", function()
  it("writes the CSV, prints the summary and exits 0", function()
    local code, out, _, dir = hydlua(nil, helpers.path("scripts/case2.lua") .. " --no-plot")
    assert.are.equal(0, code)
    assert.truthy(out:find("peak cap flow", 1, true))
    assert.truthy(out:find("min accumulator", 1, true))
    local f = assert(io.open(dir .. "/out/case2.csv"))
    local header = f:read("l")
    f:close()
    assert.truthy(header:find("^t %[s%],ycmd %[%-%],yv %[%-%]"))
    assert.truthy(header:find("qrodg [gpm]", 1, true))
  end)

  it("switches to the listing's constants with --variant listing", function()
    local code, out = hydlua(nil, helpers.path("scripts/case1.lua") .. " --no-plot --variant listing")
    assert.are.equal(0, code)
    assert.truthy(out:find("(listing)", 1, true))
  end)

  it("refuses an unknown option with a one-line message and a non-zero status", function()
    local code, _, err = hydlua(nil, helpers.path("scripts/case1.lua") .. " --bogus")
    assert.are_not.equal(0, code)
    assert.truthy(err:find("unknown option '--bogus' (options: --variant", 1, true))
    code, _, err = hydlua(nil, helpers.path("scripts/case1.lua") .. " --varient listing")
    assert.are_not.equal(0, code)
    assert.truthy(err:find("unknown option '--varient'; did you mean --variant? (options:", 1, true))
  end)

  it("keeps the CSV and says how to install gnuplot when it is missing", function()
    local code, _, err, dir = hydlua("HYD_GNUPLOT=/nonexistent/gnuplot", helpers.path("scripts/case1.lua"))
    assert.are_not.equal(0, code)
    assert.truthy(err:find("apt-get install gnuplot-nox", 1, true))
    assert.is_true(exists(dir .. "/out/case1.csv"))
    assert.is_false(exists(dir .. "/out/case1.png"))
  end)
end)

describe("scripts/paper.lua", function()
  it("writes the section 4 report for both presets into --out DIR itself", function()
    local code, _, err, dir = hydlua(nil, helpers.path("scripts/paper.lua") .. " --no-plot --out report")
    assert.are.equal(0, code, err)
    assert.is_false(exists(dir .. "/report/paper"))
    assert.is_false(exists(dir .. "/out"))
    local f = assert(io.open(dir .. "/report/README.md"))
    local report = f:read("a")
    f:close()
    for _, needle in ipairs { "peak cap flow", "about +15GPM", "velocity reversals after closing",
        "W_N eq. 25", "| listing | 8.5 |" } do
      assert.truthy(report:find(needle, 1, true), needle)
    end
    assert.is_true(exists(dir .. "/report/case3_listing.csv"))
  end)
end)
