-- hyd.study_run: running a study's design (hyd.sweep's or hyd.montecarlo's):
-- builds and validates each row's parameter set, hands them to core.sweep a chunk
-- at a time (memory stays bounded), turns its results into rows, and records the
-- study's digest. hyd.fit runs its sets through core_set and run_core too.
local core = require("hyd.core")
local params = require("hyd.params")
local hyd_paths = require("hyd.paths")
local opts = require("hyd.study_options")
local study = require("hyd.study")

local M = {}
local fmt = string.format
local bad, show, named_list, parse_output = opts.bad, opts.show, opts.named_list, opts.parse_output
local check_int, check_shard, UNIT, RESERVED = opts.check_int, opts.check_shard, opts.UNIT, opts.RESERVED
local new_study = study.new
local number_text = core.fmt

-- --- the study's digest: what makes two runs of a script the same study ----------------------

-- A 64-bit FNV-1a digest of s, as 16 hex digits (Lua integers wrap like uint64).
local function fnv1a(s)
  local h = -3750763034362895579   -- 0xcbf29ce484222325
  for k = 1, #s do h = (h ~ s:byte(k)) * 1099511628211 end
  return fmt("%016x", h)
end

-- A canonical text of a study's definition: tables with sorted keys, numbers that
-- round-trip, signals as their expression (tostring); a Lua function has no text
-- but its kind, so two studies differing only in a function command digest alike.
local function canon(v, out)
  local t = type(v)
  if t == "table" and getmetatable(v) == nil then
    local keys = {}
    for k in pairs(v) do keys[#keys + 1] = k end
    table.sort(keys, function(a, b)
      local ta, tb = type(a), type(b)
      if ta ~= tb then return ta < tb end
      return a < b
    end)
    out[#out + 1] = "{"
    for _, k in ipairs(keys) do canon(k, out); out[#out + 1] = "="; canon(v[k], out); out[#out + 1] = ";" end
    out[#out + 1] = "}"
  elseif t == "number" then out[#out + 1] = number_text(v)
  elseif t == "string" then out[#out + 1] = fmt("%q", v)
  elseif t == "function" then out[#out + 1] = "function"
  else out[#out + 1] = t .. ":" .. tostring(v) end
  return out
end

local function digest_of(definition)
  return fnv1a(table.concat(canon(definition, {})))
end

-- --- running ------------------------------------------------------------------------------------------

local function U() return require("hyd.units") end

-- The set core.sweep runs for row set p: p itself, or an SI set converted to the
-- core's inch-lbf units as hyd.system converts it; nil and the message of
-- hyd.system when it is invalid.
local function core_set(p, si)
  local ip = p
  if si then
    ip = U().params_from_si(p)
    ip.units = nil
  end
  if ip.axes ~= nil then   -- the axes' complete sets, in the axes' order (lua/hyd/axes.lua)
    local names, sets = require("hyd.axes").check(ip)
    if not names then return nil, sets end
    return sets
  end
  local valid, msg = params.validate(ip)
  if not valid then return nil, si and U().si_message(msg, p) or msg end
  return ip
end

M.core_set = core_set   -- for hyd.fit, which runs its sets through core.sweep too

-- core.sweep(sets, copts): res, info, or nil and the message of its checks of
-- the inputs (command, load_force, solver, controller: sys:simulate's readers),
-- which are the study's misuse. Called through pcall, so the message carries no
-- location in this file, and worded under the study's name (what) for the caller
-- to raise at its own caller. Other errors (memory) pass unchanged.
local function run_core(sets, copts, what)
  local ok, res, info = pcall(core.sweep, sets, copts)
  if ok then return res, info end
  if type(res) ~= "string" then error(res, 0) end
  return nil, what .. ": " .. res:gsub("^hyd%.sweep: ", "", 1):gsub("^simulate: ", "", 1)
end

M.run_core = run_core   -- hyd.fit's runs, likewise

-- The part of hyd.sweep and hyd.montecarlo after the design: names (columns of the
-- varied values), n (rows in all), value(i) (the values of row i).
local function run_design(o, what, design, meta)
  local base = o.params
  if base == nil then base = require("hyd.presets").tm101644() end
  if type(base) ~= "table" then bad("%s: params must be a parameter table, got %s", what, type(base)) end
  -- several axes on one supply (lua/hyd/axes.lua): each row's set goes to the core
  -- as its axes' complete sets; command, reference, controller and load_force by
  -- axis name, which the core reads as sys:simulate reads them
  local axis_names = require("hyd.axes").names(base)
  if base.axes ~= nil and not axis_names then
    local ok, msg = params.validate(base)
    bad("%s: params: %s", what, ok and "bad axes" or msg)
  end
  -- A study on an SI set (units = "si") takes its varied values in SI, and its
  -- runs report in SI as those of hyd.system on the set would: each row's set is
  -- converted once, as hyd.system converts it, and the C core shows the columns
  -- with the column table's factors.
  local si = base.units == "si"
  if si then
    base = params.copy(base)
  elseif base.units ~= nil and base.units ~= "in-lbf" then
    bad("%s: params.units = %s: expected \"si\" or \"in-lbf\" (or no units)", what, show(base.units))
  elseif base.units == "in-lbf" then
    base = params.copy(base)
    base.units = nil
  end
  if o.command == nil and o.controller == nil then
    bad("%s: command is required (a signal, number or function), or reference and controller", what)
  end
  local workers = check_int(o.workers, what, "workers", 1) or core.cpu_count()
  local shard = check_shard(o.shard, what)
  local chunk = check_int(o.chunk, what, "chunk", 1) or math.max(256, 64 * workers)
  if o.progress ~= nil and type(o.progress) ~= "boolean" then
    bad("%s: progress must be a boolean, got %s", what, type(o.progress))
  end
  if o.t_end ~= nil and type(o.t_end) ~= "number" then bad("%s: t_end must be a number, got %s", what, type(o.t_end)) end
  local t_end = o.t_end or 1.0

  local out_names, out_specs = named_list(o.outputs or {}, what .. ": outputs")
  local reductions, columns, units = {}, { "i" }, { i = "-", status = "-", message = "-" }
  local taken = {}
  local msg = hyd_paths.check_controller(design.names, o.controller, what, base)
  if msg then bad("%s", msg) end
  local vary_ctl = false
  for _, name in ipairs(design.names) do
    columns[#columns + 1] = name
    if hyd_paths.controller_of(name) ~= nil then
      units[name] = hyd_paths.controller_unit(name, si)
      vary_ctl = true
    else
      -- a field the set has not: refused here, not row by row
      local pmsg = hyd_paths.check_param(base, name, what)
      if pmsg then bad("%s", pmsg) end
      local sec, key = hyd_paths.field_of(name)   -- "axes.aileron.actuator.bore": actuator, bore
      units[name] = si and U().param_unit(sec, key, "si") or UNIT[sec .. "." .. key]
    end
    taken[name] = true
  end
  local kind = { si = si, closed = o.controller ~= nil }
  if axis_names then
    kind.axes = {}
    for _, a in ipairs(axis_names) do kind.axes[a] = true end
  end
  for k, name in ipairs(out_names) do
    if RESERVED[name] or taken[name] then bad("%s: outputs.%s: the name is taken by a column", what, name) end
    taken[name] = true
    local r, unit = parse_output(name, out_specs[k], t_end, what, kind)
    reductions[k] = r
    columns[#columns + 1] = name
    units[name] = unit
  end
  columns[#columns + 1] = "status"
  columns[#columns + 1] = "message"

  -- The rows this process runs: all, or every N-th from the K-th.
  local ids = {}
  local first, step = 1, 1
  if shard then first, step = shard[1], shard[2] end
  for i = first, design.n, step do ids[#ids + 1] = i end

  local copts = { command = o.command, reference = o.reference, controller = o.controller, load_force = o.load_force,
                  load_torque = o.load_torque,
                  t_end = o.t_end, output_dt = o.output_dt, solver = o.solver,
                  outputs = reductions, workers = workers, units = si and "si" or nil, axes = axis_names }
  local rows, elapsed, used, note = {}, 0.0, 1, nil
  local printed = 0   -- tenths of progress lines printed (progress = true, no terminal)
  local start = 1
  repeat
    local sets, map, ctls = {}, {}, vary_ctl and {} or nil
    for idx = start, math.min(start + chunk - 1, #ids) do
      local i = ids[idx]
      local vals = design.value(i)
      local row = { i = i }
      for j, name in ipairs(design.names) do row[name] = vals[j] end
      local p = hyd_paths.params(base, design.names, vals)
      local ok, valid, err = pcall(core_set, p, si)
      if not ok then valid, err = nil, tostring(valid) end
      local ctl
      if valid and vary_ctl then
        -- the row's own PID: the C constructor refuses a bad gain, failing the row
        local built, c = pcall(hyd_paths.controller, o.controller, design.names, vals)
        if built then ctl = c else valid, err = nil, tostring(c) end
      elseif not valid then
        err = "hyd.system: " .. tostring(err)
      end
      if valid then
        sets[#sets + 1] = valid
        map[#map + 1] = row
        if ctls then ctls[#ctls + 1] = ctl end
      else
        row.status, row.message = "failed", err
      end
      rows[#rows + 1] = row
    end
    copts.controllers = ctls
    if o.progress ~= false then
      -- invalid rows of this chunk count as done: C reports the valid ones
      local nchunk = math.min(start + chunk - 1, #ids) - start + 1
      -- progress = true asked for: lines (one per ~10 %) when stderr is no terminal
      copts.progress = { before = start - 1 + nchunk - #sets, total = #ids, elapsed = elapsed,
        lines = o.progress == true, printed = printed }
    end
    local res, info = run_core(sets, copts, what)
    if not res then bad("%s", info) end
    for k, r in ipairs(res) do
      local row = map[k]
      row.status = r.status
      if r.status == "ok" then
        for j, name in ipairs(out_names) do row[name] = r[j] end
      else
        row.message = r.message
      end
    end
    elapsed = elapsed + info.elapsed
    printed = info.printed or printed
    used = math.max(used, info.workers)
    note = note or info.note
    start = start + chunk
  until start > #ids

  meta.workers, meta.elapsed, meta.note, meta.shard, meta.total = used, elapsed, note, shard, design.n
  -- what makes two runs of the script the same study: every shard records it. Every
  -- option that changes a row is in (a key per input, so that a value cannot pass
  -- for another input's); workers, chunk, shard and progress change none.
  meta.digest = digest_of({ what, design.names, design.n, design.definition, base, command = o.command,
    reference = o.reference, controller = o.controller, load_force = o.load_force,
    load_torque = o.load_torque, t_end = o.t_end,
    output_dt = o.output_dt, solver = o.solver, outputs = o.outputs })
  meta.outputs, meta.varied = out_names, design.names
  return new_study(columns, units, rows, meta)
end

M.run_design = run_design

return M
