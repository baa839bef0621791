-- hyd.fmu: a system as an FMI 2.0 co-simulation FMU (issue 19).
--   hyd.fmu.export(p, path [, { name, inputs, outputs, parameters, tolerance, binary }])
--     -> true, guid, nvars, or nil, "path: reason", errno (an I/O failure, as the
--     other writers); a bad field, name or option raises naming it.
--   hyd.fmu.main(args): the command line `hydlua --fmu out.fmu [options]`.
-- A set with axes (several axes on one supply) gives one FMU of the whole system,
-- its variables named as a run's columns: inputs "<axis>.ycmd", "<axis>.load_force";
-- outputs "<axis>.x" per axis and "pacc", "qsup" for the supply and the totals;
-- parameters "axes.<axis>.<section>.<key>" per axis and "<section>.<key>" shared.
-- The archive, modelDescription.xml and the resource file are written in C
-- (src/lua/l_fmu.c, src/fmu/); the lists of names they accept come from the C
-- tables (hyd.column_table, hyd.core.schema()), and so do the defaults below.
local core = require("hyd.core")
local options = require("hyd.options")

local M = {}

M.default_name = "TM101644Actuator"
M.default_inputs = { "ycmd", "load_force" }

-- Every column an open-loop run of the system shows, but t (the importer's time)
-- and ycmd (an input). With axes (names, sets: hyd.axes.check's) the shared and
-- total columns unprefixed, then each axis's own and total ones "<axis>.<col>".
local function shows(c, p)
  local rotary = type(p) == "table" and type(p.actuator) == "table" and p.actuator.kind == "rotary"
  return (c.when == "always" or (rotary and c.when == "rotary")) and c.name ~= "t" and c.name ~= "ycmd"
end

function M.default_outputs(p, names, sets)
  local out = {}
  for _, c in ipairs(core.column_table) do
    if shows(c, p) and (not names or c.scope ~= "axis") then out[#out + 1] = c.name end
  end
  for i, a in ipairs(names or {}) do
    for _, c in ipairs(core.column_table) do
      if shows(c, sets[i]) and c.scope ~= "shared" then out[#out + 1] = a .. "." .. c.name end
    end
  end
  return out
end

local function default_inputs_of(names)
  if not names then return M.default_inputs end
  local out = {}
  for _, a in ipairs(names) do
    for _, k in ipairs(M.default_inputs) do out[#out + 1] = a .. "." .. k end
  end
  return out
end

-- Every numeric field of the schema (not a kind, nor valve.order: they change the
-- state vector; nor a table, valve.lap, valve.flow_curve), and of two alternatives
-- (valve.tau, valve.bandwidth_hz) the one p gives.
-- With axes: the shared sections' fields once, then each axis's own as
-- "axes.<axis>.<path>".
local TABLE_RULE = { lap = true, curve = true }
local function numeric_fields(p, keep)
  local out = {}
  for _, f in ipairs(core.schema().params) do
    local given = type(p[f.section]) == "table" and p[f.section][f.key] ~= nil
    if f.rule ~= "enum" and f.rule ~= "order" and not TABLE_RULE[f.rule] and (not f.alt or given)
      and keep(f) then
      out[#out + 1] = f.path
    end
  end
  return out
end

function M.default_parameters(p, names, sets)
  if not names then return numeric_fields(p, function() return true end) end
  local axes = require("hyd.axes")
  local out = numeric_fields(sets[1], function(f) return not axes.per_axis[f.section] end)
  for i, a in ipairs(names) do
    for _, path in ipairs(numeric_fields(sets[i], function(f) return axes.per_axis[f.section] end)) do
      out[#out + 1] = "axes." .. a .. "." .. path
    end
  end
  return out
end

local keys = { "name", "inputs", "outputs", "parameters", "tolerance", "binary" }

function M.export(p, path, opts)
  opts = opts == nil and {} or opts
  if type(opts) ~= "table" then
    error("hyd.fmu.export: options must be a table, got " .. type(opts), 2)
  end
  options.check(opts, keys, "hyd.fmu.export")
  if type(path) ~= "string" then error("hyd.fmu.export: path must be a string, got " .. type(path), 2) end
  local name = opts.name or M.default_name
  if type(name) ~= "string" or not name:match("^[%a_][%w_]*$") then
    error(string.format("hyd.fmu.export: name = %s: expected an identifier (letters, digits, _), "
      .. "the FMU's modelIdentifier and file name", tostring(name)), 2)
  end
  local tol = opts.tolerance or 1e-6
  if type(tol) ~= "number" or not (tol > 0 and tol < 1) then
    error("hyd.fmu.export: tolerance = " .. tostring(tol) .. ": expected a number in (0, 1)", 2)
  end
  for _, k in ipairs { "inputs", "outputs", "parameters" } do
    if opts[k] ~= nil and type(opts[k]) ~= "table" then
      error("hyd.fmu.export: " .. k .. " must be a list of names, got " .. type(opts[k]), 2)
    end
  end
  local sys = require("hyd").system(p)   -- every field checked, an SI set converted
  local ip = sys:params()                -- the in-lbf set the system was built from
  local names, sets
  if #sys:axes() > 0 then                -- each axis's complete set, as the core's system
    names, sets = require("hyd.axes").check(ip)
    if not names then error("hyd.fmu.export: " .. sets, 2) end
  end
  return core.fmu_export(sets or ip, path, name, opts.inputs or default_inputs_of(names),
    opts.outputs or M.default_outputs(ip, names, sets),
    opts.parameters or M.default_parameters(ip, names, sets), tol, opts.binary, names)
end

M.usage = "usage: hydlua --fmu out.fmu [--params file] [--name id] [--outputs a,b,...] "
  .. "[--parameters a,b,...] [--tolerance rtol]"

local function list(s) local t = {} for n in s:gmatch("[^,%s]+") do t[#t + 1] = n end return t end

-- `hydlua --fmu out.fmu ...`: the default preset, or the set in --params (a file
-- hyd.params.save wrote), exported to out.fmu; prints what it wrote.
function M.main(args)
  local flags = { "--params", "--name", "--outputs", "--parameters", "--tolerance", "--help" }
  local path, o, file = nil, {}, nil
  local i = 1
  while i <= #args do
    local a = args[i]
    if a == "--help" then print(M.usage) return true end
    if a:sub(1, 2) == "--" then
      local v = args[i + 1]
      if not v then error(a .. " needs a value (" .. M.usage .. ")", 0) end
      if a == "--params" then file = v
      elseif a == "--name" then o.name = v
      elseif a == "--outputs" then o.outputs = list(v)
      elseif a == "--parameters" then o.parameters = list(v)
      elseif a == "--tolerance" then o.tolerance = tonumber(v) or v
      else options.flag_error(a, flags, M.usage) end
      i = i + 2
    elseif path then
      error("one output file only: " .. path .. " and " .. a .. " (" .. M.usage .. ")", 0)
    else
      path, i = a, i + 1
    end
  end
  if not path then error("no output file (" .. M.usage .. ")", 0) end
  local hyd = require("hyd")
  local p
  if file then
    local err
    p, err = hyd.params.load(file)
    if not p then error(err, 0) end
  else
    p = hyd.presets.tm101644()
  end
  local ok, guid, n = M.export(p, path, o)
  if not ok then error(guid, 0) end
  print(string.format("%s: FMI 2.0 co-simulation FMU %s, %d variables, guid %s", path,
    o.name or M.default_name, n, guid))
  return true
end

return M
