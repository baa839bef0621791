-- hyd.fit: parameter estimation from measured runs. Levenberg-Marquardt
-- (cminpack's lmder, src/sim/lsq.c) adjusts the estimated parameters of a model
-- until its run matches the data in the least-squares sense:
--
--   local fit = hyd.fit{
--     params = hyd.presets.tm101644(),            -- the start (nominal) set
--     command = sig,                              -- or reference + controller; or none:
--                                                 -- data = run brings its own inputs
--     data = run | "test.csv",                    -- a run, or a CSV with a time column t
--     match = { x = 1, pcap = 0.01 },             -- the channels and their weights
--     estimate = { ["fluid.bulk_modulus"] = { 5e4, 3e5 }, ["actuator.coulomb"] = { 10, 200 } },
--     t_window = { 0.1, 1.0 },                    -- the samples used (default: all)
--   }
--
-- Residuals: r = w_c (model_c(t_i) - data_c(t_i)) for every matched channel c and
-- every data sample t_i in the window; the model's run is interpolated linearly at
-- the data's times (exact where they are its output times). match's numbers are
-- WEIGHTS: give w_c = 1 / sigma_c for a channel measured with noise sigma_c (in the
-- channel's unit), so each channel counts by its accuracy. The intervals use the
-- residual variance s^2 = SSR / (m - n), so a factor common to all weights changes
-- nothing; only their ratios matter.
--
-- Bounds: each estimate stays inside its { lo, hi } by the transform of
-- src/sim/lsq.h (p = lo + (hi - lo)(1 + sin u)/2, as MINUIT), the start must lie
-- strictly inside. Jacobian (jacobian = "sensitivity" | "fd"; default: the first
-- where it applies): CVODES's forward sensitivities (hyd.sensitivity.jacobian, one
-- run: open loop or closed by hyd.controller.pid's, BDF/Adams, the paths it accepts), or central finite differences
-- (relative step fd_step, default 1e-4, one-sided within a bound's reach), all 2n
-- runs of one Jacobian at once on the sweep's thread pool (core.sweep with keep).
-- The two agree to ~1e-5 of a column's norm (fit_spec); jacobian_note says why a
-- default fit fell back to differences.
--
-- Result: names (the estimated paths, in order), estimates[path], se[path] (the
-- standard errors), interval[path] = { lo, hi } (95 %: estimate -+ t(0.975, m - n)
-- se), cov and correlation (matrices in names' order; |correlation| near 1: the
-- data cannot separate the two), rms[channel] (unweighted residual RMS, channel
-- units), sigma (sqrt(s^2)), ssr, m, dof, rank, iterations, evals, jacobian_evals,
-- jacobian (the kind used), jacobian_matrix (its weighted columns at the estimate),
-- status ("ok" | "max_evals" | "failed"), message, params (the fitted set), run (its
-- run). Progress: a line per iteration on stderr when it is a terminal (progress =
-- true: always; false: never).
local core = require("hyd.core")
local options = require("hyd.options")
local paths = require("hyd.paths")
local params_mod = require("hyd.params")

local M = {}
local fmt = string.format

local KEYS = {}
for _, k in ipairs { "params", "command", "reference", "controller", "load_force", "load_torque", "data", "match",
  "estimate", "t_window", "t_end", "output_dt", "solver", "fd_step", "max_evals", "ftol", "xtol",
  "progress", "workers", "jacobian" } do KEYS[k] = true end

local function show(v)
  if type(v) == "string" then return fmt("%q", v) end
  return tostring(v)
end

local function is_pid(c) return (getmetatable(c) or {}).__name == "hyd.PID" end
-- A Lua controller, alone or on an axis (controller = { aileron = ... }): its law has
-- no derivative for the sensitivities to carry.
local function lua_controller(c)
  if c == nil or is_pid(c) then return false end
  if type(c) ~= "table" or c.update then return true end
  for _, v in pairs(c) do
    if not is_pid(v) then return true end
  end
  return false
end
local function finite(v) return type(v) == "number" and v == v and v ~= math.huge and v ~= -math.huge end

-- --- data -------------------------------------------------------------------------------

-- A CSV with a header line (fields "name [unit]" or "name"), as run:write_csv
-- writes it: { name = column array }, or raises naming the file.
local function read_csv(path)
  local f, err = io.open(path, "rb")
  if not f then error("hyd.fit: data: " .. tostring(err), 0) end
  local text = f:read("a")
  f:close()
  if not text then error(fmt("hyd.fit: data %s: unreadable", path), 0) end
  -- RFC 4180 records, parsed by the study reader's parser (hyd.sweep)
  local recs = require("hyd.sweep").parse_csv(text:gsub("^\239\187\191", ""), path)
  local names, cols, row = nil, {}, 0
  for lineno, rec in ipairs(recs) do
    local blank = #rec == 1 and type(rec[1]) == "string" and not rec[1]:match("%S")
    if not blank and not (type(rec[1]) == "string" and rec[1]:match("^%s*#")) then
      if not names then
        names = {}
        for i, h in ipairs(rec) do
          h = type(h) == "table" and h.quoted or h:match("^%s*(.-)%s*$")
          names[i] = h:match("^(.-)%s*%[") or h
          cols[names[i]] = {}
        end
      else
        if #rec ~= #names then
          error(fmt("hyd.fit: data %s: line %d has %d fields, the header %d", path, lineno, #rec, #names), 0)
        end
        row = row + 1
        for i, v in ipairs(rec) do
          local x = tonumber(type(v) == "table" and v.quoted or v)
          if not x then error(fmt("hyd.fit: data %s: line %d: %s is not a number", path, lineno, show(v)), 0) end
          cols[names[i]][row] = x
        end
      end
    end
  end
  if not names then error(fmt("hyd.fit: data %s: no header line", path), 0) end
  return cols, names
end

-- The data's columns: get(name) -> array or nil, and the names it has.
local function data_source(data)
  if type(data) == "string" then
    local cols, names = read_csv(data)
    return function(name) return cols[name] end, names, data
  end
  if type(data) == "userdata" and pcall(function() return data.columns end) and data.columns then
    local names = data:columns()
    local have = {}
    for _, n in ipairs(names) do have[n] = true end
    return function(name) return have[name] and data:get(name) or nil end, names, "the run"
  end
  error("hyd.fit: data must be a run or the path of a CSV file, got " .. type(data), 0)
end

-- --- statistics ----------------------------------------------------------------------------

-- The 97.5 % point of Student's t with dof degrees of freedom: exact (to 16
-- digits) up to 5, else the Cornish-Fisher expansion about the normal's: relative
-- error 4.4e-5 at 6, 3.6e-6 at 10, 1.2e-9 at 50, 4e-11 at 100.
local T975 = { 12.706204736174707, 4.302652729749464, 3.182446305283710, 2.776445105197799,
  2.570581835636314 }
local function t975(dof)
  if dof < 6 then return T975[math.max(1, math.floor(dof))] end
  local z, v = 1.959963984540054, dof
  local z3, z5, z7, z9 = z ^ 3, z ^ 5, z ^ 7, z ^ 9
  return z + (z3 + z) / (4 * v) + (5 * z5 + 16 * z3 + 3 * z) / (96 * v ^ 2)
    + (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * v ^ 3)
    + (79 * z9 + 776 * z7 + 1482 * z5 - 1920 * z3 - 945 * z) / (92160 * v ^ 4)
end
M.t975 = t975

-- --- the fit ---------------------------------------------------------------------------------

local function named(t, what)
  if type(t) ~= "table" then error(fmt("hyd.fit: %s must be a table, got %s", what, type(t)), 0) end
  local names = {}
  for k in pairs(t) do
    if type(k) ~= "string" then error(fmt("hyd.fit: %s: keys must be strings, got %s", what, show(k)), 0) end
    names[#names + 1] = k
  end
  table.sort(names)
  if #names == 0 then error(fmt("hyd.fit: %s is empty", what), 0) end
  return names
end

local function value_at(p, ctl, path)
  local axis, k = paths.controller_of(path)
  if axis then return ctl and ctl[axis] and ctl[axis][k] end   -- "axes.aileron.controller.kp"
  if axis == false then return ctl and ctl[k] end
  return paths.get_param(p, path)   -- "axes.aileron.actuator.bore" reads that axis
end

local function fit(o)
  if type(o) ~= "table" then error("hyd.fit: expected a table of options, got " .. type(o), 0) end
  local msg = options.message(o, KEYS, "hyd.fit")
  if msg then error(msg, 0) end
  local hyd = require("hyd")
  local sweep = require("hyd.sweep")
  local base = o.params or hyd.presets.tm101644()
  if type(base) ~= "table" then error("hyd.fit: params must be a parameter table, got " .. type(base), 0) end
  -- several axes on one supply: channels "<axis>.<column>" (shared ones plain), the
  -- runs on core.sweep's workers as its studies of such sets go (inputs by axis name)
  local axis_names
  if base.axes ~= nil then
    local names_or_nil, why = require("hyd.axes").check(base)
    if not names_or_nil then error("hyd.fit: params: " .. tostring(why), 0) end
    axis_names = names_or_nil
  end
  local si = base.units == "si"

  -- the inputs: given, or those of the data's run
  local inputs = { command = o.command, reference = o.reference, controller = o.controller,
    load_force = o.load_force, load_torque = o.load_torque, solver = o.solver }
  if o.command == nil and o.reference == nil then
    local rec = type(o.data) == "userdata" and require("hyd.meta").runs[o.data]
    if not (rec and rec.inputs) then
      error("hyd.fit: command is required (a signal, number or function), or reference and controller, "
        .. "unless data is a run, whose inputs are used", 0)
    end
    for k, v in pairs(rec.inputs) do if inputs[k] == nil then inputs[k] = v end end
  end
  if o.data == nil then error("hyd.fit: data is required (a run or a CSV path)", 0) end
  local get, data_names, where = data_source(o.data)

  -- estimated paths and their bounds; the start is the parameter set's value
  local names = named(o.estimate, "estimate")
  local x0, lo, hi = {}, {}, {}
  for j, path in ipairs(names) do
    local kind, kmsg = paths.kind(path, "hyd.fit: estimate")
    if not kind then error(kmsg, 0) end
    kmsg = kind == "param" and paths.check_param(base, path, "hyd.fit: estimate")
    if kmsg then error(kmsg, 0) end
    local b = o.estimate[path]
    if type(b) ~= "table" or not finite(b[1]) or not finite(b[2]) then
      error(fmt("hyd.fit: estimate[%s] = %s: expected { lo, hi } (finite numbers)", show(path), show(b)), 0)
    end
    if b[1] >= b[2] then
      error(fmt("hyd.fit: estimate[%s] = { %s, %s }: lo >= hi (expected lo < hi)", show(path),
        core.fmt(b[1]), core.fmt(b[2])), 0)
    end
    lo[j], hi[j] = b[1], b[2]
  end
  local cmsg = paths.check_controller(names, inputs.controller, "hyd.fit", base)
  if cmsg then error(cmsg, 0) end
  for j, path in ipairs(names) do
    local v = value_at(base, inputs.controller, path)
    if not finite(v) then error(fmt("hyd.fit: %s has no numeric start value in params (got %s)", path, show(v)), 0) end
    if not (lo[j] < v and v < hi[j]) then
      error(fmt("hyd.fit: %s = %s (the start, from params) is not inside estimate's (%s, %s)", path,
        core.fmt(v), core.fmt(lo[j]), core.fmt(hi[j])), 0)
    end
    x0[j] = v
  end

  -- the matched channels: columns of a run, present in the data
  local channels = named(o.match, "match")
  local column = {}
  for _, c in ipairs(core.column_table) do column[c.name] = c end
  local weight = {}
  local is_axis = {}
  for _, a in ipairs(axis_names or {}) do is_axis[a] = true end
  local function known(c)   -- "aileron.x" of a set with axes: that axis's column
    local a, rest = c:match("^([^.]+)%.(.+)$")
    if a and is_axis[a] then return column[rest] ~= nil and column[rest].scope ~= "shared" end
    return column[c] ~= nil and not (axis_names and column[c].scope == "axis")
  end
  for _, c in ipairs(channels) do
    if not known(c) or c == "t" then
      error(fmt("hyd.fit: match: unknown column %s (see hyd.columns%s)", show(c),
        params_mod.suggest(c, core.columns)), 0)
    end
    local w = o.match[c]
    if not finite(w) or w <= 0 then
      error(fmt("hyd.fit: match.%s = %s: expected a weight > 0 (1/sigma for noise sigma)", c, show(w)), 0)
    end
    weight[c] = w
    if not get(c) then
      error(fmt("hyd.fit: data %s has no column %s (it has %s)", where, show(c), table.concat(data_names, ", ")), 0)
    end
  end
  local tdata = get("t")
  if not tdata then
    error(fmt("hyd.fit: data %s has no time column t (it has %s)", where, table.concat(data_names, ", ")), 0)
  end

  -- the samples used
  local w0, w1 = -math.huge, math.huge
  if o.t_window ~= nil then
    local tw = o.t_window
    if type(tw) ~= "table" or not finite(tw[1]) or not finite(tw[2]) or tw[1] >= tw[2] then
      error("hyd.fit: t_window must be { t0, t1 } with t0 < t1", 0)
    end
    w0, w1 = tw[1], tw[2]
  end
  local idx = {}
  for i, t in ipairs(tdata) do
    if t >= w0 and t <= w1 then idx[#idx + 1] = i end
  end
  if #idx == 0 then error("hyd.fit: no data sample inside t_window", 0) end
  for i = 2, #idx do
    if tdata[idx[i]] <= tdata[idx[i - 1]] then   -- (NaN times never pass the window)
      error(fmt("hyd.fit: data %s: the times must increase (row %d)", where, idx[i]), 0)
    end
  end
  local ts, obs = {}, {}
  for k, i in ipairs(idx) do ts[k] = tdata[i] end
  for _, c in ipairs(channels) do
    local col, v = get(c), {}
    for k, i in ipairs(idx) do v[k] = col[i] end
    obs[c] = v
  end
  local m = #channels * #ts
  if m < #names then
    error(fmt("hyd.fit: %d residuals cannot determine %d parameters", m, #names), 0)
  end

  -- the model's runs: to the last sample, sampled as the data where it is regular
  local t_end = o.t_end or (inputs.t_end and math.max(inputs.t_end, ts[#ts])) or ts[#ts]
  local output_dt = o.output_dt
  if output_dt == nil then
    output_dt = type(o.data) == "userdata" and inputs.output_dt or nil
    if output_dt == nil and #tdata > 1 then
      output_dt = (tdata[#tdata] - tdata[1]) / (#tdata - 1)
    end
  end
  local keep = { "t" }
  for _, c in ipairs(channels) do keep[#keep + 1] = c end
  local copts = { command = inputs.command, reference = inputs.reference, controller = inputs.controller,
    load_force = inputs.load_force, load_torque = inputs.load_torque, t_end = t_end, output_dt = output_dt,
    solver = inputs.solver, keep = keep, workers = o.workers or core.cpu_count(), units = si and "si" or nil,
    axes = axis_names }
  local vary_ctl = false
  for _, path in ipairs(names) do if paths.controller_of(path) ~= nil then vary_ctl = true end end

  local function describe(x)
    local parts = {}
    for j, path in ipairs(names) do parts[j] = path .. " = " .. core.fmt(x[j]) end
    return table.concat(parts, ", ")
  end

  -- Model values at the data's times for each point of xs, one run each, all at
  -- once on the thread pool: { [k] = { [channel] = values } }.
  local function model(xs)
    local sets, ctls = {}, vary_ctl and {} or nil
    for k, x in ipairs(xs) do
      local p = paths.params(base, names, x)
      local set, err = sweep.core_set(p, si)
      if not set then error(fmt("hyd.fit: at %s: hyd.system: %s", describe(x), err), 0) end
      sets[k] = set
      if ctls then ctls[k] = paths.controller(inputs.controller, names, x) end
    end
    copts.controllers = ctls
    local res, err = sweep.run_core(sets, copts, "hyd.fit")
    if not res then error(err, 0) end
    local out = {}
    for k, r in ipairs(res) do
      if r.status ~= "ok" then
        error(fmt("hyd.fit: the run at %s failed: %s", describe(xs[k]), tostring(r.message)), 0)
      end
      local tm, vals = r.series[1], {}
      for ci, c in ipairs(channels) do
        local col, v, lo_i = r.series[ci + 1], {}, 1
        for s, t in ipairs(ts) do
          -- linear between the model's samples around t (run:at's rule)
          while lo_i < #tm and tm[lo_i + 1] <= t do lo_i = lo_i + 1 end
          if t < tm[1] or t > tm[#tm] then
            error(fmt("hyd.fit: the data's time %s lies outside the model's run [%s, %s] s", core.fmt(t),
              core.fmt(tm[1]), core.fmt(tm[#tm])), 0)
          end
          local t0, t1 = tm[lo_i], tm[math.min(lo_i + 1, #tm)]
          if t1 <= t0 or t == t0 then v[s] = col[lo_i]
          else
            local a = (t - t0) / (t1 - t0)
            v[s] = (1 - a) * col[lo_i] + a * col[lo_i + 1]
          end
        end
        vals[c] = v
      end
      out[k] = vals
    end
    return out
  end

  local function residuals(vals)
    local f, n = {}, 0
    for _, c in ipairs(channels) do
      local w, mv, ov = weight[c], vals[c], obs[c]
      for s = 1, #ts do
        n = n + 1
        f[n] = w * (mv[s] - ov[s])
      end
    end
    return f
  end

  local h_rel = o.fd_step or 1e-4
  if not finite(h_rel) or h_rel <= 0 or h_rel >= 0.1 then
    error("hyd.fit: fd_step = " .. show(o.fd_step) .. ": expected a relative step in (0, 0.1)", 0)
  end
  -- The Jacobian: CVODES's forward sensitivities (hyd.sensitivity, one run) where
  -- they apply, central differences on the thread pool otherwise.
  local jac_kind = o.jacobian
  if jac_kind ~= nil and jac_kind ~= "fd" and jac_kind ~= "sensitivity" then
    error(fmt("hyd.fit: jacobian = %s: expected \"sensitivity\" (CVODES) or \"fd\" (central differences)",
      show(jac_kind)), 0)
  end
  local has_sens, sens = pcall(require, "hyd.sensitivity")
  local why_not   -- why sensitivities cannot serve this fit
  if not has_sens then why_not = "hyd.sensitivity is not available"
  elseif lua_controller(inputs.controller) then
    why_not = "closed-loop sensitivities take hyd.controller.pid controllers, this fit has a Lua one"
  elseif type(inputs.solver) == "table" and inputs.solver.method ~= nil and inputs.solver.method ~= "bdf"
      and inputs.solver.method ~= "adams" then
    why_not = "sensitivities need solver.method bdf or adams, not " .. tostring(inputs.solver.method)
  end
  if jac_kind == "sensitivity" and why_not then
    error("hyd.fit: jacobian = \"sensitivity\": " .. why_not .. " (jacobian = \"fd\" works)", 0)
  end
  local auto = jac_kind == nil
  jac_kind = jac_kind or (why_not and "fd" or "sensitivity")
  local note = auto and why_not and ("finite differences: " .. why_not) or nil

  -- Central differences, each step kept inside the bounds (one-sided at a bound).
  local function jacobian(x)
    local xs, steps = {}, {}
    for j = 1, #names do
      local h = h_rel * math.max(math.abs(x[j]), (hi[j] - lo[j]) * 1e-6)
      local hp, hm = math.min(h, hi[j] - x[j]), math.min(h, x[j] - lo[j])
      local up, down = { table.unpack(x) }, { table.unpack(x) }
      up[j], down[j] = x[j] + hp, x[j] - hm
      xs[#xs + 1], xs[#xs + 2] = up, down
      steps[j] = up[j] - down[j]
    end
    local vals = model(xs)
    local cols = {}
    for j = 1, #names do
      local fu, fd = residuals(vals[2 * j - 1]), residuals(vals[2 * j])
      local col, d = {}, steps[j]
      for i = 1, m do col[i] = (fu[i] - fd[i]) / d end
      cols[j] = col
    end
    return cols
  end

  -- The sensitivity Jacobian: d(model)/d(p) at the data's times, weighted as the
  -- residuals (rows in the same order: every time of channels[1], then ...).
  local function sens_jacobian(x)
    local J = sens.jacobian{ params = base, paths = names, x = x, command = inputs.command,
      reference = inputs.reference, controller = inputs.controller, load_force = inputs.load_force, load_torque = inputs.load_torque, t_end = t_end, output_dt = output_dt,
      solver = inputs.solver, times = ts, columns = channels }
    if J.status ~= "ok" then
      error(fmt("hyd.fit: the sensitivity run at %s failed: %s", describe(x), tostring(J.message)), 0)
    end
    local cols = {}
    for j = 1, #names do
      local src, col, k = J.cols[j], {}, 0
      for _, c in ipairs(channels) do
        local w = weight[c]
        for _ = 1, #ts do
          k = k + 1
          col[k] = w * src[k]
        end
      end
      cols[j] = col
    end
    return cols
  end
  -- chosen automatically, sensitivities that refuse a path (an enum, a "0 = off"
  -- field at 0: hyd.sensitivity's rules) hand over to finite differences
  local function any_jacobian(x)
    if jac_kind == "fd" then return jacobian(x) end
    if not auto then return sens_jacobian(x) end
    local ok, cols = pcall(sens_jacobian, x)
    if ok then return cols end
    if tostring(cols):find("^hyd%.fit: the sensitivity run") then error(cols, 0) end
    jac_kind, note = "fd", "finite differences: " .. tostring(cols)
    return jacobian(x)
  end

  local progress = o.progress
  if progress == nil then progress = core.stderr_is_tty() end
  local res = core.lsq{ m = m, x0 = x0, lo = lo, hi = hi, max_evals = o.max_evals, ftol = o.ftol,
    xtol = o.xtol, f = function(call, x, iter, ssr)
      if call == "residuals" then return residuals(model({ x })[1]) end
      if call == "jacobian" then return any_jacobian(x) end
      if progress then
        io.stderr:write(fmt("hyd.fit: iteration %d, rms %.6g, %s\n", iter, math.sqrt(ssr / m), describe(x)))
        io.stderr:flush()
      end
    end }

  -- the statistics at the estimate
  local n = #names
  local dof = m - res.rank
  local tq = dof > 0 and t975(dof) or 0 / 0
  local out = { names = names, estimates = {}, se = {}, interval = {}, cov = res.cov, correlation = {},
    x = res.x, ssr = res.ssr, m = m, dof = dof, rank = res.rank, sigma = dof > 0 and math.sqrt(res.ssr / dof) or 0 / 0,
    iterations = res.iterations, evals = res.nfev, jacobian_evals = res.njev, status = res.status,
    message = res.message, jacobian = jac_kind, jacobian_note = note, channels = channels, rms = {},
    t_quantile = tq, jacobian_matrix = res.jacobian }
  for j, path in ipairs(names) do
    local se = math.sqrt(res.cov[j][j])
    out.estimates[path], out.se[path] = res.x[j], se
    out.interval[path] = { res.x[j] - tq * se, res.x[j] + tq * se }
  end
  for i = 1, n do
    out.correlation[i] = {}
    for j = 1, n do
      out.correlation[i][j] = res.cov[i][j] / math.sqrt(res.cov[i][i] * res.cov[j][j])
    end
  end
  local k = 0
  for _, c in ipairs(channels) do
    local s = 0
    for _ = 1, #ts do
      k = k + 1
      local e = res.residuals[k] / weight[c]
      s = s + e * e
    end
    out.rms[c] = math.sqrt(s / #ts)
  end
  -- the fitted set and its run, as sys:simulate gives it
  out.params = paths.params(base, names, res.x)
  local ctl = inputs.controller
  if vary_ctl then ctl = paths.controller(inputs.controller, names, res.x) end
  out.controller = ctl
  out.run = hyd.system(out.params):simulate{ command = inputs.command, reference = inputs.reference,
    controller = ctl, load_force = inputs.load_force, load_torque = inputs.load_torque, t_end = t_end, output_dt = output_dt,
    solver = inputs.solver }
  return out
end

--- hyd.fit{ params, command | reference + controller, data, match, estimate,
--- t_window, t_end, output_dt, solver, load_force | load_torque, fd_step = 1e-4, max_evals = 200,
--- ftol = 1e-10, xtol = 1e-10, progress, workers } -> the fit (above).
function M.fit(o)
  local ok, res = pcall(fit, o)
  if ok then return res end
  if type(res) ~= "string" then error(res, 0) end
  res = res:gsub("^[^\n]-fit%.lua:%d+: ", "", 1)
  if res:find("^hyd%.fit: ") then
    -- one of hyd.fit's messages, raised inside core.lsq's callback, which appends
    -- a traceback (the last one: a failed run's message may hold its function's)
    local at, from = nil, 1
    repeat
      local k = res:find("\nstack traceback:\n", from, true)
      if k then at, from = k, k + 1 end
    until not k
    if at then res = res:sub(1, at - 1) end
  end
  error(res, 2)
end

return M
