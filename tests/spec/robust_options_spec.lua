-- robust_options_spec.lua: the options of sys:simulate, sys:linearize, sys:trim and
-- the signal constructors are checked like parameters: wrong types, non-finite
-- numbers, out-of-range values and unknown keys raise an error that names the
-- option (and, where it is a number, the value); nothing runs on a bad option.
local hyd = require "hyd"
local S = hyd.signal

local NAN, INF = 0 / 0, math.huge
local sys = hyd.system(hyd.presets.tm101644())
local case1 = 0.3 * (S.step(0.2) - S.step(0.7))

-- pcall(f, ...) must fail with a string message containing every fragment.
local function refuses(fragments, f, ...)
  local ok, err = pcall(f, ...)
  assert(not ok, "accepted; expected an error mentioning " .. table.concat(fragments, ", "))
  assert(type(err) == "string", "error object is a " .. type(err))
  for _, frag in ipairs(fragments) do
    assert(err:find(frag, 1, true), ("message %q does not mention %q"):format(err, frag))
  end
  return err
end

local function opts(extra)
  local o = { command = case1, t_end = 0.5, output_dt = 1e-3 }
  for k, v in pairs(extra) do o[k] = v end
  return o
end

local function simulate(o) return sys:simulate(o) end

describe("sys:simulate options", function()
  local tried = 0
  local function bad(fragments, o)
    tried = tried + 1
    refuses(fragments, simulate, o)
  end

  it("refuses t_end <= 0, non-finite or not a number", function()
    for _, v in ipairs { 0, -1, -1e-300, NAN, INF, -INF } do bad({ "simulate", "t_end" }, opts { t_end = v }) end
    for _, v in ipairs { "1", {}, true } do bad({ "simulate", "t_end", type(v) }, opts { t_end = v }) end
  end)

  it("refuses output_dt <= 0, larger than t_end, non-finite or not a number", function()
    for _, v in ipairs { 0, -1e-3, NAN, INF, 0.6, 1 } do bad({ "simulate", "output_dt" }, opts { output_dt = v }) end
    for _, v in ipairs { "1e-3", {}, false } do bad({ "simulate", "output_dt" }, opts { output_dt = v }) end
    -- default output_dt is t_end / 1000, so a t_end alone is fine; too many samples is not
    bad({ "simulate", "output_dt" }, opts { t_end = 100, output_dt = 1e-7 })
  end)

  it("refuses unknown option keys, naming them and the known ones", function()
    bad({ "unknown option 'tend'", "t_end" }, opts { tend = 1 })
    bad({ "unknown option 'commands'" }, opts { commands = case1 })
    bad({ "unknown option '1'" }, opts { [1] = true })
    bad({ "unknown option" }, opts { [true] = 1 })
  end)

  it("refuses a missing or malformed command", function()
    local o = opts {}
    o.command = nil
    bad({ "simulate", "command" }, o)
    bad({ "command", "string" }, opts { command = "0.3" })
    bad({ "command", "table" }, opts { command = { 0.3 } })
    bad({ "command", "nan" }, opts { command = NAN })
    bad({ "command", "inf" }, opts { command = INF })
    bad({ "command", "boolean" }, opts { command = true })
  end)

  it("refuses an unknown solver method and malformed solver options", function()
    bad({ "solver", "method", "rk45" }, opts { solver = { method = "rk45" } })
    bad({ "solver", "method", "BDF" }, opts { solver = { method = "BDF" } })
    bad({ "solver", "method" }, opts { solver = { method = 1 } })
    bad({ "solver", "method" }, opts { solver = { method = {} } })
    bad({ "solver must be a table", "string" }, opts { solver = "bdf" })
    bad({ "solver", "unknown option 'reltol'" }, opts { solver = { reltol = 1e-6 } })
    for _, key in ipairs { "rtol", "max_steps", "max_events", "h0", "hmax", "max_order" } do
      for _, v in ipairs { NAN, INF, -1, "1" } do bad({ "solver", key }, opts { solver = { [key] = v } }) end
    end
    for _, key in ipairs { "rtol", "max_events", "max_order" } do
      bad({ "solver", key }, opts { solver = { [key] = 0 } })
    end
    bad({ "solver", "max_order" }, opts { solver = { max_order = 6 } })         -- BDF: 1..5
    bad({ "solver", "max_order" }, opts { solver = { method = "adams", max_order = 13 } })
    bad({ "solver", "max_order" }, opts { solver = { max_order = 2.5 } })
  end)

  it("refuses non-positive or malformed absolute tolerances", function()
    for _, v in ipairs { 0, -1e-6, NAN, INF } do bad({ "solver", "atol" }, opts { solver = { atol = v } }) end
    bad({ "solver", "atol", "string" }, opts { solver = { atol = "1e-6" } })
    bad({ "solver", "atol", "boolean" }, opts { solver = { atol = true } })
  end)

  it("refuses options that are not a table", function()
    for _, v in ipairs { 1, "t_end=1", true } do
      tried = tried + 1
      refuses({ "table expected" }, sys.simulate, sys, v)
    end
    tried = tried + 1
    refuses({ "table expected" }, sys.simulate, sys)
    tried = tried + 1
    refuses({ "hyd.System expected" }, sys.simulate, {}, opts {})
  end)

  it("still simulates after all those refusals", function()
    local run = sys:simulate(opts {})
    assert.are.equal("ok", run.status)
    assert.are.equal(501, #run)
    print(string.format("robust_options: %d malformed simulate calls refused", tried))
  end)
end)

describe("sys:linearize and sys:trim options", function()
  local function lin(o) return sys:linearize(o) end

  it("refuses options that are not a table or have unknown keys", function()
    refuses({ "linearize", "table" }, lin, nil)
    refuses({ "linearize", "table" }, lin, 8.5)
    refuses({ "linearize", "unknown option 'xx'" }, lin, { x = 8.5, xx = 1 })
    refuses({ "trim", "unknown option 'xx'" }, sys.trim, sys, { x = 8.5, xx = 1 })
  end)

  it("refuses a missing, non-numeric, non-finite or out-of-stroke position", function()
    refuses({ "linearize", "x" }, lin, {})
    refuses({ "linearize", "x", "string" }, lin, { x = "8.5" })
    for _, v in ipairs { NAN, INF, -INF } do refuses({ "linearize", "finite" }, lin, { x = v }) end
    for _, v in ipairs { 0.5, 16.5, -3, 100 } do refuses({ "linearize", "outside the stroke" }, lin, { x = v }) end
    refuses({ "trim", "x" }, sys.trim, sys, { x = NAN })
  end)

  it("refuses a bad ycmd or direction", function()
    refuses({ "linearize", "ycmd", "string" }, lin, { x = 8.5, ycmd = "0" })
    refuses({ "linearize", "finite" }, lin, { x = 8.5, ycmd = NAN })
    refuses({ "linearize", "ycmd", "opens the valve" }, lin, { x = 8.5, ycmd = 0.5 })
    refuses({ "linearize", "ycmd", "spool travel" }, lin, { x = 8.5, ycmd = 2 })
    for _, v in ipairs { 0, 2, NAN } do refuses({ "linearize", "direction" }, lin, { x = 8.5, direction = v }) end
    refuses({ "linearize", "direction", "string" }, lin, { x = 8.5, direction = "up" })
  end)

  it("refuses bad Bode frequencies", function()
    local l = sys:linearize { x = 8.5 }
    refuses({ "bode" }, l.bode, l, nil)
    refuses({ "bode" }, l.bode, l, {})
    for _, v in ipairs { 0, -1, NAN, INF, "1" } do refuses({ "bode", "frequency 1" }, l.bode, l, { v }) end
    refuses({ "bode", "increase" }, l.bode, l, { 10, 1 })
  end)

  it("refuses non-finite matrices and frequencies in the numeric core", function()
    refuses({ "eig", "finite" }, hyd.core.eig, { { NAN } })
    refuses({ "eig", "finite" }, hyd.core.eig, { { INF, 0 }, { 0, 1 } })
    refuses({ "eig", "rows" }, hyd.core.eig, {})
    refuses({ "eig", "row 2" }, hyd.core.eig, { { 1, 2 }, 3 })
    refuses({ "freqresp", "w[1]", "finite" }, hyd.core.freqresp, { { -1 } }, { 1 }, { { 1 } }, { NAN })
    refuses({ "freqresp", "B[1]", "finite" }, hyd.core.freqresp, { { -1 } }, { INF }, { { 1 } }, { 1 })
  end)
end)

describe("signal constructors and operators", function()
  it("refuse a missing, non-numeric or non-finite argument, naming function and argument", function()
    for name, arg in pairs { const = "v", step = "t0", ramp = "t0" } do
      local fn = "hyd.signal." .. name
      refuses({ fn, arg, "no value" }, S[name])
      for _, v in ipairs { "0.2", {}, true, print } do refuses({ fn, arg, type(v) }, S[name], v) end
      refuses({ fn, arg, "nan" }, S[name], NAN)
      refuses({ fn, arg, "inf" }, S[name], INF)
      refuses({ fn, arg, "-inf" }, S[name], -INF)
    end
  end)

  it("refuse bad operands of + - * and bad call arguments", function()
    local s = S.step(0.2)
    refuses({ "right operand of '+'", "nil" }, function() return s + nil end)
    refuses({ "left operand of '-'", "string" }, function() return "1" - s end)
    refuses({ "right operand of '*'", "nan" }, function() return s * NAN end)
    refuses({ "left operand of '+'", "inf" }, function() return INF + s end)
    refuses({ "right operand of '*'", "table" }, function() return s * {} end)
    refuses({ "arithmetic" }, function() return s / 2 end)
    refuses({ "hyd.Signal(t)", "t", "nan" }, s, NAN)
    refuses({ "hyd.Signal(t)", "t", "string" }, s, "0.5")
    refuses({ "hyd.Signal(t)", "t", "no value" }, s)
    refuses({ "hyd.Signal expected" }, s.breakpoints, {})
  end)
end)

-- One spelling for every option table, C's and Lua's (src/lua/l_options.c,
-- lua/hyd/options.lua): "did you mean" when a known name is a small edit away
-- (Damerau-Levenshtein <= max(2, len / 3)), else the list of known names.
describe("unknown option keys, everywhere", function()
  local function exactly(msg, f, ...)
    local ok, err = pcall(f, ...)
    assert.is_false(ok)
    assert.is_truthy(err:find(msg, 1, true), ("message %q is not %q"):format(err, msg))
    return err
  end
  local lin = hyd.system(hyd.presets.tm101644()):linearize { x = 8.5 }

  it("suggest the option a small edit away, in C and in Lua", function()
    exactly("simulate: unknown option 'outputdt'; did you mean output_dt?", simulate, opts { outputdt = 1e-3 })
    exactly("simulate: unknown option 'comand'; did you mean command?", simulate, { comand = case1, t_end = 1 })
    exactly("solver: unknown option 'rtlo'; did you mean rtol?", simulate, opts { solver = { rtlo = 1e-6 } })
    exactly("hyd.signal.sine: unknown option 'freqhz'; did you mean freq_hz?", S.sine, { freqhz = 1 })
    exactly("hyd.controller.pid: unknown option 'kpp'; did you mean kp?", hyd.controller.pid, { kp = 1, kpp = 2 })
    exactly("linearize: unknown option 'dirction'; did you mean direction?", sys.linearize, sys, { x = 8.5, dirction = 1 })
    exactly("plot_bode: unknown option 'titel'; did you mean title?", lin.plot_bode, lin, "/dev/null", { titel = "" })
    exactly("hyd.presets.tm101644: unknown option 'varient'; did you mean variant?", hyd.presets.tm101644, { varient = "listing" })
    exactly("hyd.sweep: unknown option 'outptus'; did you mean outputs?", hyd.sweep,
      { params = hyd.presets.tm101644(), vary = {}, command = case1, t_end = 0.1, outptus = {} })
    exactly("controller.step_info: unknown option 'bnad'; did you mean band?", hyd.controller.step_info,
      sys:simulate(opts {}), { from = 0, to = 1, t0 = 0, bnad = 0.1 })
    exactly("hyd.plot: layout: unknown key 'panel'; did you mean panels?", hyd.plot.run, sys:simulate(opts {}),
      "/dev/null.png", { panel = {} })
  end)

  it("list the known options instead of guessing when none is near", function()
    local err = exactly("simulate: unknown option 'zzz' (expected one of ", simulate, opts { zzz = 1 })
    assert.is_nil(err:find("did you mean", 1, true))
    assert.is_truthy(err:find("output_dt", 1, true))
    exactly("linearize: unknown option 'qq' (expected one of direction, paper_assumptions, x, ycmd)",
      sys.linearize, sys, { x = 8.5, qq = 1 })
    -- two letters two edits from "dt": not a guess worth making
    exactly("solver: unknown option 'zq' (expected one of ", simulate, opts { solver = { zq = 1 } })
  end)

  it("core.suggest: one edit distance for options and parameters", function()
    local core = hyd.core
    assert.are.equal("output_dt", core.suggest("outptu_dt", { "t_end", "output_dt" }))   -- a transposition
    assert.are.equal("output_dt", core.suggest("outputdt", { output_dt = true, t_end = true }))
    assert.is_nil(core.suggest("xyz", { "t_end", "output_dt" }))
    assert.is_nil(core.suggest("x", { "y" }))
    assert.is_nil(core.suggest(string.rep("a", 100), { string.rep("a", 99) }))
    assert.are.equal("; did you mean valve.bandwidth_hz?",
      hyd.params.suggest("valve.bandwith_hz", { "valve.tau", "valve.bandwidth_hz" }))
  end)
end)
