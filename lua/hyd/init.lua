-- hyd: the public module. The C core (hyd.core) integrates; this file ties it to
-- the pure-Lua half: presets, parameter validation, signals, plotting.
local core = require("hyd.core")
local params = require("hyd.params")

local hyd = {
  core = core,
  version = core.version,
  presets = require("hyd.presets"),
  signal = require("hyd.signal"),
  params = params,
  columns = core.columns,
  units = core.units,
}

-- hyd.system(params): validates every field (type, range, unknown keys, cross
-- checks) and returns a hyd.System built from a private copy of the table.
function hyd.system(p)
  local ok, msg = params.validate(p)
  if not ok then error("hyd.system: " .. msg, 2) end
  return core.system(params.copy(p))
end

local tools = require("hyd.tools")
hyd.merge = tools.merge
hyd.describe = tools.describe
require("hyd.run")   -- adds run:summary and run:slice to core.Run

-- Methods of hyd.System written in Lua.
local linear = require("hyd.linear")
hyd.linear = linear
function core.System.linearize(sys, opts)
  return linear.linearize(sys, opts, hyd.system)
end

-- run:plot(path [, layout [, opts]]): the run drawn with hyd.plot; the paper's
-- five-panel layout when none is given. Returns the path, or nil and a message.
function core.Run.plot(run, path, layout, opts)
  return require("hyd.plot").run(run, path, layout or require("hyd.figures").tm101644(), opts)
end

-- Loaded on first use: plotting needs nothing from the core.
setmetatable(hyd, { __index = function(t, k)
  if k == "plot" or k == "figures" or k == "scenario" then
    local m = require("hyd." .. k)
    rawset(t, k, m)
    return m
  end
end })

return hyd
