-- hyd.study_stats: statistics and figures of a study's columns (methods of
-- hyd.Study, added when lua/hyd/study.lua is loaded).
--
--   st:stats(col [, { percentiles = { 5, 25, 50, 75, 95 } }]) -> {
--       n (rows with a finite value), missing (rows without: failed runs, NaN),
--       mean, sd (sample standard deviation, n - 1; 0 for one value), min, max,
--       median, p = { [5] = ..., [25] = ..., ... } }
--     Percentiles interpolate linearly between order statistics (Hyndman-Fan
--     type 7, as R's and NumPy's default): p(q) = x[h] + (h - floor h)(x[h+1] - x[h])
--     at h = 1 + (n - 1) q / 100 of the sorted values. A column without a finite
--     value raises.
--
--   st:plot(path, { hist = col [, bins = 20] } | { x = col, y = col } [, title =])
--     A histogram of one column (counts per bin over [min, max]) or a scatter of
--     one column against another (an output against a varied input, say), drawn by
--     hyd.plot (gnuplot): the path, or nil and a message. Failed rows are left out.
local options = require("hyd.options")

local M = {}
local fmt = string.format

local function finite(v) return type(v) == "number" and v == v and v ~= math.huge and v ~= -math.huge end

local function values(st, col, what)
  local has = false
  for _, c in ipairs(st:columns()) do if c == col then has = true end end
  if not has then error(fmt("study:%s: unknown column %s (see study:columns())", what, tostring(col)), 3) end
  local out, missing = {}, 0
  for _, r in ipairs(st.rows) do
    local v = r[col]
    if r.status == "ok" and finite(v) then out[#out + 1] = v else missing = missing + 1 end
  end
  return out, missing
end

local function percentile(sorted, q)
  local n = #sorted
  local h = 1 + (n - 1) * q / 100
  local lo = math.floor(h)
  if lo >= n then return sorted[n] end
  return sorted[lo] + (h - lo) * (sorted[lo + 1] - sorted[lo])
end

function M.stats(st, col, opts)
  opts = opts or {}
  if type(opts) ~= "table" then error("study:stats: opts must be a table, got " .. type(opts), 2) end
  options.check(opts, { percentiles = true }, "study:stats")
  local qs = opts.percentiles or { 5, 25, 50, 75, 95 }
  if type(qs) ~= "table" then error("study:stats: percentiles must be a list of numbers in [0, 100]", 2) end
  for i, q in ipairs(qs) do
    if type(q) ~= "number" or not (q >= 0 and q <= 100) then
      error(fmt("study:stats: percentiles[%d] = %s: expected a number in [0, 100]", i, tostring(q)), 2)
    end
  end
  local x, missing = values(st, col, "stats")
  if #x == 0 then error(fmt("study:stats: column %s has no finite value (%d rows)", col, missing), 2) end
  -- mean and variance in two passes (the second on deviations: no cancellation)
  local sum = 0
  for _, v in ipairs(x) do sum = sum + v end
  local mean = sum / #x
  local ss = 0
  for _, v in ipairs(x) do ss = ss + (v - mean) ^ 2 end
  local sorted = table.move(x, 1, #x, 1, {})
  table.sort(sorted)
  local r = { n = #x, missing = missing, mean = mean, sd = #x > 1 and math.sqrt(ss / (#x - 1)) or 0,
    min = sorted[1], max = sorted[#sorted], median = percentile(sorted, 50), p = {} }
  for _, q in ipairs(qs) do r.p[q] = percentile(sorted, q) end
  return r
end

-- A table of columns seen as a run (columns, get, unit) for hyd.plot.
local function as_run(cols, units)
  local names = {}
  for _, c in ipairs(cols) do names[#names + 1] = c.name end
  local by = {}
  for _, c in ipairs(cols) do by[c.name] = c.data end
  return {
    columns = function() return names end,
    get = function(_, n) return by[n] end,
    unit = function(_, n) return units[n] end,
  }
end

function M.plot(st, path, opts)
  if type(opts) ~= "table" then error("study:plot: expected an options table ({ hist = col } or { x =, y = })", 2) end
  options.check(opts, { hist = true, bins = true, x = true, y = true, title = true }, "study:plot")
  local unit = function(c) local u = st:unit(c); return (u and u ~= "-") and fmt(" [%s]", u) or "" end
  if opts.hist ~= nil then
    if opts.x ~= nil or opts.y ~= nil then error("study:plot: give hist, or x and y, not both", 2) end
    local bins = opts.bins or 20
    if math.type(bins) ~= "integer" or bins < 1 or bins > 10000 then
      error("study:plot: bins must be an integer in [1, 10000], got " .. tostring(bins), 2)
    end
    local x = values(st, opts.hist, "plot")
    if #x == 0 then return nil, "study:plot: column " .. opts.hist .. " has no finite value" end
    local lo, hi = math.huge, -math.huge
    for _, v in ipairs(x) do lo, hi = math.min(lo, v), math.max(hi, v) end
    if hi == lo then lo, hi = lo - 0.5, hi + 0.5 end
    local w = (hi - lo) / bins
    local centre, count = {}, {}
    for b = 1, bins do centre[b], count[b] = lo + (b - 0.5) * w, 0 end
    for _, v in ipairs(x) do
      local b = math.min(bins, math.floor((v - lo) / w) + 1)
      count[b] = count[b] + 1
    end
    local run = as_run({ { name = opts.hist, data = centre }, { name = "count", data = count } },
      { [opts.hist] = st:unit(opts.hist), count = "-" })
    local layout = { title = opts.title or fmt("%s: %d runs", opts.hist, #x), x = opts.hist,
      x_label = opts.hist .. unit(opts.hist),
      panels = { { title = "histogram", left = { "count" }, left_label = "runs per bin", style = "boxes" } } }
    return require("hyd.plot").run(run, path, layout)
  end
  if opts.x == nil or opts.y == nil then error("study:plot: give hist = col, or x = col and y = col", 2) end
  if opts.bins ~= nil then error("study:plot: bins is for a histogram (hist = col)", 2) end
  values(st, opts.x, "plot")
  values(st, opts.y, "plot")
  local xs, ys = {}, {}
  for _, r in ipairs(st.rows) do
    if r.status == "ok" and finite(r[opts.x]) and finite(r[opts.y]) then
      xs[#xs + 1], ys[#ys + 1] = r[opts.x], r[opts.y]
    end
  end
  if #xs == 0 then return nil, "study:plot: no row has both " .. opts.x .. " and " .. opts.y end
  local yname = opts.y == opts.x and (opts.y .. "_") or opts.y
  local run = as_run({ { name = opts.x, data = xs }, { name = yname, data = ys } },
    { [opts.x] = st:unit(opts.x), [yname] = st:unit(opts.y) })
  local layout = { title = opts.title or fmt("%s against %s: %d runs", opts.y, opts.x, #xs), x = opts.x,
    x_label = opts.x .. unit(opts.x),
    panels = { { title = "", left = { yname }, left_label = opts.y .. unit(opts.y), style = "points" } } }
  return require("hyd.plot").run(run, path, layout)
end

return M
