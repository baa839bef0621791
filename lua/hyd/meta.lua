-- hyd.meta: what a run was made from, written beside its CSV so the result can be
-- reproduced from its files.
--
--   run:write_csv(path [, names], { meta = true })
--     Writes the CSV, then <path without .csv>.meta.lua through the one writer: a
--     table literal with the parameter set as given to hyd.system (units and
--     comments from the schema), simulate's options (a signal as its expression,
--     tostring(sig); a number as itself; a Lua function or Lua controller as
--     "function", which cannot be reproduced: reproducible = false), the run's
--     status, message and solver statistics, the columns written, the hydlua
--     version and the source revision (`git describe` at build time, "unknown"
--     without git). Returns true, or nil, message (the CSV's or the sidecar's).
--
--   hyd.meta.load(path) -> the table, or nil, "path:line: message" (parsed, not run)
--   hyd.meta.reproduce(m) -> a new run: hyd.system(m.params):simulate(the options),
--     the expressions evaluated with hyd.signal's constructors only. Raises for a
--     run that is not reproducible.
local core = require("hyd.core")

-- lua/hyd/paramfile.lua writes and reads the sidecar: loaded when one is, not when
-- a run is only recorded (every sys:simulate records its options).
local function paramfile() return require("hyd.paramfile") end

local M = {}

-- Filled by hyd.system and sys:simulate (init.lua): the parameter set each system
-- was made from and the options each run was made with. Weak: a dropped run or
-- system takes its entry with it.
M.systems = setmetatable({}, { __mode = "k" })
M.runs = setmetatable({}, { __mode = "k" })

M.format = "hydlua run metadata 1"

-- The inputs of sys:simulate that are signals, numbers or functions (a motor's
-- load is load_torque, a cylinder's load_force).
M.INPUTS = { "command", "reference", "load_force", "load_torque" }


-- One input (one of M.INPUTS) as it can be written: a number, or
-- the signal's expression; a function is not reproducible.
local function input(v)
  if v == nil or type(v) == "number" then return v, true end
  if type(v) == "table" then   -- a system with axes: one input by axis name
    local t, ok = {}, true
    for k, x in pairs(v) do
      local r
      t[k], r = input(x)
      ok = ok and r
    end
    return t, ok
  end
  if type(v) == "function" then return "function", false end
  local s = tostring(v)
  if s:match("^function") or s:match("^hyd%.Fn") or s:find("fn(", 1, true) then return s, false end
  return s, true
end

local function plain(v)
  if type(v) ~= "table" then return v end
  local c = {}
  for k, x in pairs(v) do c[k] = plain(x) end
  return c
end

-- What sys:simulate(opts) was given, as plain values.
function M.describe_options(opts)
  local d, ok = {}, true
  for _, k in ipairs(M.INPUTS) do
    local v, r = input(opts[k])
    d[k] = v
    ok = ok and r
  end
  d.t_end, d.output_dt = opts.t_end, opts.output_dt
  d.solver = plain(opts.solver)
  local function pid_of(c)
    if type(c) == "userdata" and pcall(function() return c.kp end) and c.kp ~= nil then
      local t = { pid = {} }
      for _, f in ipairs(core.pid_keys) do t.pid[f] = c[f] end
      return t
    end
  end
  local c = opts.controller
  if c ~= nil then
    d.controller = pid_of(c)
    if not d.controller and type(c) == "table" and c.update == nil then
      -- a system with axes: a controller by axis name
      d.controller = {}
      for k, v in pairs(c) do
        d.controller[k] = pid_of(v)
        if not d.controller[k] then d.controller, ok = "lua controller", false; break end
      end
    elseif not d.controller then
      d.controller, ok = "lua controller", false
    end
  end
  return d, ok
end

function M.record(run, sys, opts)
  if type(opts) ~= "table" then return end
  local d, ok = M.describe_options(opts)
  -- the set, not the system: a run must not keep its system alive
  M.runs[run] = { params = M.systems[sys], simulate = d, reproducible = ok,
    -- the inputs themselves, for hyd.fit{ data = run } without a command
    inputs = { command = opts.command, reference = opts.reference, controller = opts.controller,
      load_force = opts.load_force, load_torque = opts.load_torque, t_end = opts.t_end,
      output_dt = opts.output_dt, solver = opts.solver } }
end

-- The sidecar's path: case2.csv -> case2.meta.lua.
function M.path_for(csv)
  return (csv:gsub("%.[cC][sS][vV]$", "")) .. ".meta.lua"
end

function M.text(run, csv, names)
  local rec = M.runs[run]
  if not rec then return nil, "run:write_csv: meta: this run's options are not known (made by hyd.sweep?)" end
  local p = rec.params
  local m = {
    format = M.format,
    hydlua = { version = core.version, revision = core.revision },
    csv = csv:match("[^/]*$"),
    columns = names or run:columns(),
    simulate = rec.simulate,
    reproducible = rec.reproducible and p ~= nil,
    status = run.status, message = run.message,
    stats = plain(run.stats),
    t_end = run.t_end,
  }
  local L = { "-- " .. M.format .. " (run:write_csv{ meta = true }; hyd.meta.load reads it,",
    "-- hyd.meta.reproduce runs it again).", "return {" }
  local keys = {}
  for k in pairs(m) do keys[#keys + 1] = k end
  table.sort(keys)
  for _, k in ipairs(keys) do L[#L + 1] = string.format("  %s = %s,", k, paramfile().literal(m[k], "  ")) end
  if p then
    L[#L + 1] = "  params = {"
    paramfile().param_lines(p, "    ", L)
    L[#L + 1] = "  },"
  end
  L[#L + 1] = "}"
  return table.concat(L, "\n") .. "\n"
end

function M.write(run, csv, names)
  local text, err = M.text(run, csv, names)
  if not text then return nil, err end
  return core.write_file(M.path_for(csv), text, "run:write_csv")
end

function M.load(path)
  return paramfile().read(path, "hyd.meta.load")
end

-- An expression of hyd.signal's constructors (tostring(sig)), evaluated with those
-- names only.
local function signal_of(expr, what)
  if type(expr) == "table" then   -- by axis name
    local t = {}
    for k, e in pairs(expr) do t[k] = signal_of(e, what .. "." .. k) end
    return t
  end
  if type(expr) ~= "string" then return expr end
  local env = setmetatable({}, { __index = require("hyd.signal") })
  local f, err = load("return " .. expr, "=" .. what, "t", env)
  if not f then error("hyd.meta.reproduce: " .. what .. " = " .. expr .. ": " .. err, 3) end
  return f()
end

function M.reproduce(m)
  if type(m) ~= "table" or m.format ~= M.format then
    error("hyd.meta.reproduce: expected a table read by hyd.meta.load", 2)
  end
  if not m.reproducible then
    error("hyd.meta.reproduce: the run used a Lua function or controller, which the metadata cannot hold", 2)
  end
  local hyd = require("hyd")
  local s = m.simulate
  local opts = { t_end = s.t_end, output_dt = s.output_dt, solver = s.solver }
  for _, k in ipairs(M.INPUTS) do opts[k] = signal_of(s[k], k) end
  if type(s.controller) == "table" and s.controller.pid then
    opts.controller = hyd.controller.pid(s.controller.pid)
  elseif type(s.controller) == "table" then   -- by axis name
    opts.controller = {}
    for k, c in pairs(s.controller) do opts.controller[k] = hyd.controller.pid(c.pid) end
  end
  return hyd.system(m.params):simulate(opts)
end

return M
