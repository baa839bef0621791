-- hyd: the public module. The C core (hyd.core) integrates; this file ties it to
-- the pure-Lua half: presets, parameter validation, signals, plotting.
local core = require("hyd.core")
local params = require("hyd.params")

-- Also, on first use (the lazy table at the end): hyd.controller, hyd.units
-- (conversions; hyd.units.<column> is still the column's unit), hyd.merge and
-- hyd.describe (lua/hyd/tools.lua); hyd.columns, hyd.column_table (every column a
-- run can have, src/model/columns.c: which appear when, their units and meaning)
-- and hyd.states (the continuous states, src/model/states.c) from the core.
local hyd = {
  core = core,
  version = core.version,
  presets = require("hyd.presets"),
  signal = require("hyd.signal"),
  params = params,
}

-- hyd.system(params): validates every field (type, range, unknown keys, cross
-- checks) and returns a hyd.System built from a private copy of the table.
-- A set with units = "si" is converted to the core's inch-lbf units first (hyd.units),
-- and the system's runs come back in SI.
local make_system
function hyd.system(p)
  local sys = make_system(p)
  require("hyd.meta").systems[sys] = params.copy(p)   -- for run metadata
  return sys
end

-- Several axes on one supply (lua/hyd/axes.lua): one complete single-axis set per
-- axis, each checked as a set without axes is, and the names, to the core.
local function make_axes_system(p, units)
  local axes = require("hyd.axes")
  local ip = units == "si" and hyd.units.params_from_si(p) or params.copy(p)
  ip.units = nil
  local names, sets, i, raw = axes.check(ip)
  if not names then
    if units == "si" and i then
      local si_names, si_sets = axes.expand(p)
      sets = axes.rename(hyd.units.si_message(raw, si_sets[i]), si_names[i])
    end
    error("hyd.system: " .. sets, 3)
  end
  return core.system(sets, units or "in-lbf", names, ip)
end

function make_system(p)
  local units = type(p) == "table" and p.units
  if units and units ~= "si" and units ~= "in-lbf" then
    error(string.format("hyd.system: units = %s: expected \"si\" or \"in-lbf\"",
      type(units) == "string" and string.format("%q", units) or tostring(units)), 3)
  end
  if type(p) == "table" and p.axes ~= nil then return make_axes_system(p, units) end
  if units then
    local ip = units == "si" and hyd.units.params_from_si(p) or params.copy(p)
    ip.units = nil
    local ok, msg = params.validate(ip)
    if not ok then error("hyd.system: " .. (units == "si" and hyd.units.si_message(msg, p) or msg), 3) end
    return core.system(ip, units)
  end
  local ok, msg = params.validate(p)
  if not ok then error("hyd.system: " .. msg, 3) end
  return core.system(params.copy(p))
end

-- run:summary and run:slice: lua/hyd/run.lua adds them to core.Run when first
-- called (a tail call, so its error levels still point at the caller).
for _, k in ipairs { "summary", "slice" } do
  if rawget(core.Run, k) == nil then
    local stub
    function stub(...)
      require("hyd.run")
      local f = rawget(core.Run, k)
      assert(f ~= stub, "hyd.run did not define run:" .. k)
      return f(...)
    end
    core.Run[k] = stub
  end
end

-- Methods of hyd.System written in Lua.
function core.System.linearize(sys, opts)
  return require("hyd.linear").linearize(sys, opts, hyd.system)
end
local c_trim = core.System.trim
function core.System.trim(sys, opts)
  return require("hyd.linear").trim(c_trim, sys, opts)
end

-- Run metadata (lua/hyd/meta.lua): each run remembers what it was made from, and
-- run:write_csv(path [, names], { meta = true }) writes it beside the CSV.
local c_simulate = core.System.simulate
function core.System.simulate(sys, opts)
  local run = c_simulate(sys, opts)
  require("hyd.meta").record(run, sys, opts)
  return run
end
local c_write_csv = core.Run.write_csv
function core.Run.write_csv(run, path, names, opts)
  if opts == nil then return c_write_csv(run, path, names) end
  if type(opts) ~= "table" then error("run:write_csv: opts must be a table, got " .. type(opts), 2) end
  require("hyd.options").check(opts, { meta = true }, "run:write_csv")
  local ok, err = c_write_csv(run, path, names)
  if not ok then return nil, err end
  if opts.meta then return require("hyd.meta").write(run, path, names) end
  return true
end

-- run:plot(path [, layout [, opts]]): the run drawn with hyd.plot; the paper's
-- five-panel layout when none is given. Returns the path, or nil and a message.
-- A run of a system with axes gets hyd.figures.axes's layout.
function core.Run.plot(run, path, layout, opts)
  local figures = require("hyd.figures")
  if not layout then
    local axes = figures.axes_of(run)
    layout = #axes > 0 and figures.axes(axes) or figures.tm101644()
  end
  return require("hyd.plot").run(run, path, layout, opts)
end

-- Loaded on first use, so a script pays only for what it uses (each module is
-- compiled when loaded, the larger part of a short script's start): hyd.plot,
-- hyd.figures, hyd.scenario, hyd.linear, and hyd.sweep (with hyd.montecarlo and
-- hyd.dist from the same module), hyd.optimize and hyd.fit, hyd.sensitivity, hyd.fmu,
-- hyd.controller, hyd.units, hyd.merge and hyd.describe; the core's tables too.
local LAZY = { plot = "hyd.plot", figures = "hyd.figures", scenario = "hyd.scenario",
  linear = "hyd.linear", sweep = "hyd.sweep", meta = "hyd.meta", sensitivity = "hyd.sensitivity",
  fmu = "hyd.fmu", controller = "hyd.controller", units = "hyd.units" }
local TOOLS = { merge = true, describe = true }
local CORE = { columns = true, column_table = true, states = true }
setmetatable(hyd, { __index = function(t, k)
  if LAZY[k] then
    local m = require(LAZY[k])
    rawset(t, k, m)
    return m
  elseif TOOLS[k] or CORE[k] then
    local v = TOOLS[k] and require("hyd.tools")[k] or core[k]
    rawset(t, k, v)
    return v
  elseif k == "montecarlo" or k == "dist" then
    return t.sweep[k]
  elseif k == "optimize" or k == "fit" then   -- lua/hyd/optimize.lua, lua/hyd/fit.lua
    local f = require("hyd." .. k)[k]
    rawset(t, k, f)
    return f
  elseif k == "paths" then
    return require("hyd.paths")
  end
end })

return hyd
