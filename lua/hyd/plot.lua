-- hyd.plot: figures of simulation runs, drawn by Debian's gnuplot (pure Lua).
--
--   plot.run(run, path, layout [, opts])    one run
--   plot.runs(path, layout, runs [, opts])  several runs overlaid, one key entry each
--   plot(path, layout, runs [, opts])       the same, calling the module
--
-- A run is anything with run:columns(), run:get(name) and (optionally) run:unit(name).
-- A layout is a plain table (see hyd.figures for the paper's):
--   { title = "...", panels = { { title = "...", left = {"ycmd"}, right = {"x"},
--                                 left_label = "...", right_label = "..." }, ... } }
-- Panels are stacked top to bottom; the x axis is t unless layout.x names another
-- column (layout.x_label labels it, layout.logx = true makes it logarithmic, as for
-- Bode plots; its ticks are 1-2-5 per decade with minor ticks between), layout.points =
-- true marks every data point (sparse data such as a study's rows); a panel's style =
-- "lines" | "linespoints" | "points" | "boxes" (a histogram) overrides it. Axis labels default
-- to "name [unit]"; the x label is on the bottom panel only, the key above each plot. The output type follows the extension of path: .png (pngcairo) or .svg.
-- opts: width, height (pixels; default 900 x 300 per panel), title (overrides
-- layout.title), labels (one key label per run), gnuplot (executable; default env
-- HYD_GNUPLOT, then "gnuplot").
--
-- Errors follow luaposix's two regimes:
--   * misuse raises: a bad layout, an unknown column, a bad or unknown option key, a
--     path without .png/.svg, a run without the methods above, empty, ragged or
--     non-numeric data;
--   * runtime failure returns nil, message (one line): gnuplot missing ("gnuplot not
--     found: install it with ..."), gnuplot failing (the command and gnuplot's own
--     messages), the target directory missing or not writable.
-- On success the path is returned. NaN and infinities are plotted as gaps.
-- The output goes through the one writer (core.write_file): gnuplot draws into a
-- temporary file, which is then written to path atomically (a temporary file
-- beside a regular path, renamed over it); on failure an existing file is untouched.
-- Directories are not created: that is the caller's job.

local M = {}

-- Okabe-Ito palette: distinguishable for colour-blind readers and in greyscale.
-- Exposed so specs can look for the series' pixels in a rendered PNG.
M.colors = { "#0072b2", "#d55e00", "#009e73", "#cc79a7", "#e69f00", "#56b4e9",
  "#000000", "#f0e442" }

M.default_width = 900
M.panel_height = 300            -- default height per panel, pixels
M.install_hint = "gnuplot not found: install it with `apt-get install gnuplot-nox`"

local OPTION_KEYS = { width = true, height = true, title = true, labels = true,
  gnuplot = true }
local LAYOUT_KEYS = { title = true, panels = true, x = true, x_label = true, logx = true,
  points = true }
local PANEL_KEYS = { title = true, left = true, right = true, left_label = true,
  right_label = true, style = true }
-- A panel's style: how its series are drawn (default: the layout's, lines).
local STYLES = { lines = "lines", linespoints = "linespoints pt 7 ps 0.8",
  points = "points pt 7 ps 0.6", boxes = "boxes fs solid 0.5 border" }

local fmt = string.format

-- Misuse raises a tagged error; the public functions re-raise its text at their
-- caller's line, whatever depth of checker found it.
local MISUSE = {}
local function misuse(msg, ...)
  error(setmetatable({ msg = "hyd.plot: " .. fmt(msg, ...) }, MISUSE), 0)
end

-- noun: "option" for opts, "key" for a layout's and a panel's fields.
local function check_keys(t, allowed, where, noun)
  local msg = require("hyd.options").message(t, allowed, where, noun)
  if msg then misuse("%s", msg) end
end

local function check_string(v, where, optional)
  if v == nil and optional then return end
  if type(v) ~= "string" then
    misuse("%s: expected a string, got %s", where, type(v))
  end
end

local function check_names(v, where)
  if v == nil then return {} end
  if type(v) ~= "table" then
    misuse("%s: expected an array of column names, got %s", where, type(v))
  end
  local n = #v
  for k in pairs(v) do
    if math.type(k) ~= "integer" or k < 1 or k > n then
      misuse("%s: expected an array of column names, got key '%s'", where, tostring(k))
    end
  end
  for i = 1, n do
    if type(v[i]) ~= "string" then
      misuse("%s[%d]: expected a column name (string), got %s", where, i, type(v[i]))
    end
  end
  return v
end

local function check_layout(layout)
  if type(layout) ~= "table" then
    misuse("layout: expected a table, got %s", type(layout))
  end
  check_keys(layout, LAYOUT_KEYS, "layout", "key")
  check_string(layout.title, "layout.title", true)
  check_string(layout.x, "layout.x", true)
  check_string(layout.x_label, "layout.x_label", true)
  for _, k in ipairs({ "logx", "points" }) do
    if layout[k] ~= nil and type(layout[k]) ~= "boolean" then
      misuse("layout.%s: expected a boolean, got %s", k, type(layout[k]))
    end
  end
  local panels = layout.panels
  if type(panels) ~= "table" or #panels == 0 then
    misuse("layout.panels: expected a non-empty array of panels, got %s",
      type(panels) == "table" and "an empty table" or type(panels))
  end
  for i, p in ipairs(panels) do
    local where = fmt("layout.panels[%d]", i)
    if type(p) ~= "table" then misuse("%s: expected a table, got %s", where, type(p)) end
    check_keys(p, PANEL_KEYS, where, "key")
    check_string(p.title, where .. ".title", true)
    check_string(p.left_label, where .. ".left_label", true)
    check_string(p.right_label, where .. ".right_label", true)
    if p.style ~= nil and not STYLES[p.style] then
      misuse("%s.style: expected \"lines\", \"linespoints\", \"points\" or \"boxes\", got %s",
        where, tostring(p.style))
    end
    local left = check_names(p.left, where .. ".left")
    local right = check_names(p.right, where .. ".right")
    if #left + #right == 0 then
      misuse("%s: no series (left and right are both empty)", where)
    end
  end
end

local function check_opts(opts, nruns)
  if opts == nil then return {} end
  if type(opts) ~= "table" then misuse("opts: expected a table, got %s", type(opts)) end
  check_keys(opts, OPTION_KEYS, "opts")
  for _, k in ipairs({ "width", "height" }) do
    local v = opts[k]
    if v ~= nil and (math.type(v) ~= "integer" or v < 16 or v > 20000) then
      misuse("opts.%s: expected an integer number of pixels in [16, 20000], got %s",
        k, tostring(v))
    end
  end
  check_string(opts.title, "opts.title", true)
  check_string(opts.gnuplot, "opts.gnuplot", true)
  if opts.gnuplot == "" then misuse("opts.gnuplot: expected an executable, got ''") end
  if opts.labels ~= nil then
    check_names(opts.labels, "opts.labels")
    if #opts.labels ~= nruns then
      misuse("opts.labels: expected %d label(s), one per run, got %d", nruns, #opts.labels)
    end
  end
  return opts
end

local function check_path(path)
  if type(path) ~= "string" or path == "" then
    misuse("path: expected a file name, got %s", type(path) == "string" and "''" or type(path))
  end
  local ext = path:match("%.([%w]+)$")
  ext = ext and ext:lower()
  if ext ~= "png" and ext ~= "svg" then
    misuse("path '%s': unsupported extension, expected .png or .svg", path)
  end
  return ext
end

local function check_run(run, where)
  local ok = (type(run) == "table" or type(run) == "userdata")
    and pcall(function() return run.columns and run.get end)
  if not ok or type(run.columns) ~= "function" or type(run.get) ~= "function" then
    misuse("%s: expected a run (with :columns() and :get()), got %s", where, type(run))
  end
end

-- The columns the layout needs, the x column first, each once, in order of appearance.
local function needed_columns(layout)
  local x = layout.x or "t"
  local names, seen = { x }, { [x] = true }
  for _, p in ipairs(layout.panels) do
    for _, side in ipairs({ p.left or {}, p.right or {} }) do
      for _, name in ipairs(side) do
        if not seen[name] then seen[name] = true; names[#names + 1] = name end
      end
    end
  end
  return names
end

-- Fetches the needed columns of one run; raises for an unknown column (naming it and
-- listing the valid ones) or for data that is not a same-length array of numbers.
local function fetch(run, where, names)
  local valid = run:columns()
  if type(valid) ~= "table" then misuse("%s:columns(): expected an array, got %s",
    where, type(valid)) end
  local has = {}
  for _, v in ipairs(valid) do has[v] = true end
  for _, name in ipairs(names) do
    if not has[name] then
      misuse("unknown column '%s' in %s (valid columns: %s)", name, where,
        table.concat(valid, " "))
    end
  end
  local cols = {}
  for i, name in ipairs(names) do
    local c = run:get(name)
    if type(c) ~= "table" then
      misuse("%s:get('%s'): expected an array of numbers, got %s", where, name, type(c))
    end
    if i > 1 and #c ~= #cols[1] then
      misuse("%s: column '%s' has %d values, 't' has %d", where, name, #c, #cols[1])
    end
    cols[i] = c
  end
  return cols
end

local function unit_of(run, name)
  if type(run.unit) ~= "function" then return nil end
  local ok, u = pcall(run.unit, run, name)
  if ok and type(u) == "string" and u ~= "" then return u end
  return nil
end

local function label_of(run, names)
  local parts = {}
  for i, name in ipairs(names) do
    local u = unit_of(run, name)
    parts[i] = u and fmt("%s [%s]", name, u) or name
  end
  return table.concat(parts, ", ")
end

-- A number as gnuplot reads it back exactly (core.fmt, the one formatter, loaded on
-- first use); non-finite values become NaN, which gnuplot treats as a missing point
-- (a gap in the line) instead of wrecking autoscale.
local core_fmt
local function num(v, where, name, row)
  if type(v) ~= "number" then
    misuse("%s: column '%s' row %d: expected a number, got %s", where, name, row, type(v))
  end
  if v ~= v or v == math.huge or v == -math.huge then return "NaN" end
  core_fmt = core_fmt or require("hyd.core").fmt
  return core_fmt(v)
end

-- Strings: gnuplot single quotes (only '' is special) and POSIX shell single quotes.
local function gq(s) return "'" .. s:gsub("'", "''") .. "'" end
local function sq(s) return "'" .. s:gsub("'", "'\\''") .. "'" end

local function read_all(p)
  local f = io.open(p, "rb")
  if not f then return "" end
  local s = f:read("a") or ""
  f:close()
  return s
end

local function file_size(p)
  local f = io.open(p, "rb")
  if not f then return nil end
  local n = f:seek("end")
  f:close()
  return n
end

local function write_file(p, s)
  local f, err = io.open(p, "wb")
  if not f then return nil, err end
  local ok, werr = f:write(s)
  local cok, cerr = f:close()
  if not ok then return nil, werr end
  if not cok then return nil, cerr end
  return true
end

-- gnuplot's log on one line (hydlua reports errors on one line): its own messages
-- ("<script>" line N: ...) with the deleted script's name dropped; without any, every
-- non-blank line. The echoed command and its caret marker are left out.
local function summarize(log, scriptfile)
  local prefix = '"' .. scriptfile .. '" '
  local own, all, seen = {}, {}, {}
  for line in log:gmatch("[^\n]+") do
    line = line:gsub("%s+$", "")
    if line:find(prefix, 1, true) == 1 then
      line = line:sub(#prefix + 1)
      if not seen[line] then seen[line] = true; own[#own + 1] = line end
    elseif line:find("%S") and not line:find("^%s*%^$") then
      all[#all + 1] = line:gsub("^%s+", "")
    end
  end
  return table.concat(#own > 0 and own or all, "; ")
end

local function dirname(p)
  return p:match("^(.*)/[^/]*$") or "."
end

-- Tick values 1, 2, 5 per decade over [lo, hi] (positive x of a log axis), with the
-- decades' ends around them, so a range like 5-200 Hz shows more than 10 and 100.
local function log_tics(range)
  local lo, hi = range[1], range[2]
  if not (lo and hi and lo > 0 and hi >= lo) then return { "1", "10", "100" } end
  local out = {}
  local d0 = math.floor(math.log(lo, 10) + 1e-9)
  local d1 = math.ceil(math.log(hi, 10) - 1e-9)
  for d = d0, d1 do
    for _, m in ipairs({ 1, 2, 5 }) do
      local v = m * 10.0 ^ d
      if v >= lo * (1 - 1e-9) / 2 and v <= hi * 2 * (1 + 1e-9) then
        out[#out + 1] = fmt("'%s' %s", fmt("%g", v), num(v, "hyd.plot", "tics", #out + 1))
      end
    end
  end
  return out
end

-- The gnuplot script for blocks of data in `datafile` (block k = run k; column 1 = t,
-- column i = names[i]).
local function script(ext, out, datafile, layout, opts, runs, names, width, height, runs_x)
  local L = {}
  local function add(...) L[#L + 1] = fmt(...) end
  local col = {}
  for i, n in ipairs(names) do col[n] = i end
  local multi = #runs > 1
  local first = runs[1]

  if ext == "png" then
    add("set terminal pngcairo size %d,%d noenhanced font 'sans,10' linewidth 1", width, height)
  else
    add("set terminal svg size %d,%d noenhanced font 'sans,10' linewidth 1 background rgb 'white'",
      width, height)
  end
  add("set output %s", gq(out))
  add("DATA = %s", gq(datafile))
  add("set datafile missing 'NaN'")
  local title = opts.title or layout.title
  local np = #layout.panels
  if title then
    add("set multiplot layout %d,1 title %s font 'sans,12'", np, gq(title))
  else
    add("set multiplot layout %d,1", np)
  end
  -- Fixed side margins (in character widths) line the panels up under each other.
  add("set lmargin 12")
  add("set rmargin 12")
  add("set autoscale xfix")
  add("set grid xtics ytics lt 1 lc rgb '#d0d0d0' lw 1")
  add("set border lw 1")
  add("set ytics nomirror")
  -- The key sits in the top margin, under the panel title: never over the data, and
  -- away from the x label below the plot.
  add("set key tmargin center horizontal samplen 3 spacing 1 font 'sans,9'")
  local x = layout.x or "t"
  local xlabel = layout.x_label or (x .. " [" .. (unit_of(first, x) or (x == "t" and "s" or "-")) .. "]")
  if layout.logx then
    add("set logscale x")
    add("set xtics (%s)", table.concat(log_tics(runs_x), ", "))
    add("set mxtics 10")
    add("set grid mxtics lt 1 lc rgb '#ececec' lw 1")
  end
  local default_style = layout.points and STYLES.linespoints or STYLES.lines

  for pi, p in ipairs(layout.panels) do
    local left, right = p.left or {}, p.right or {}
    add("# panel %d", pi)
    add("set title %s", gq(p.title or ""))
    -- Stacked panels share the x axis: label it once, under the bottom one.
    if pi == np then add("set xlabel %s", gq(xlabel)) else add("unset xlabel") end
    -- Colour an axis like its series when it carries exactly one (single-run plots).
    local series = {}
    for _, n in ipairs(left) do series[#series + 1] = { name = n, axis = "x1y1" } end
    for _, n in ipairs(right) do series[#series + 1] = { name = n, axis = "x1y2" } end
    for si, s in ipairs(series) do
      s.color = M.colors[((multi and 1 or si) - 1) % #M.colors + 1]
    end
    local function axis_color(side)
      if multi or #side ~= 1 then return "black" end
      for _, s in ipairs(series) do if s.name == side[1] then return s.color end end
    end
    local ll = p.left_label or label_of(first, left)
    add("set ylabel %s textcolor rgb '%s'", gq(ll), axis_color(left))
    add("set ytics textcolor rgb '%s'", axis_color(left))
    if #right > 0 then
      local rl = p.right_label or label_of(first, right)
      add("set y2label %s textcolor rgb '%s'", gq(rl), axis_color(right))
      add("set y2tics textcolor rgb '%s'", axis_color(right))
    else
      add("unset y2label")
      add("unset y2tics")
    end
    local style = p.style and STYLES[p.style] or default_style
    local items = {}
    for ri = 1, #runs do
      local rlabel = multi and (opts.labels and opts.labels[ri] or ("run " .. ri))
        or (opts.labels and opts.labels[1])
      for si, s in ipairs(series) do
        local color = multi and M.colors[(ri - 1) % #M.colors + 1] or s.color
        -- Several runs: colour by run, dash by series; one run: colour by series.
        local dt = multi and si or 1
        -- Name the axis only when there are two to choose from.
        local key = s.name
        if #right > 0 then key = fmt("%s (%s)", s.name, s.axis == "x1y1" and "left" or "right") end
        if rlabel then key = rlabel .. ": " .. key end
        items[#items + 1] = fmt("DATA index %d using 1:%d axes %s with %s lw 1.5 dt %d lc rgb '%s' title %s",
          ri - 1, col[s.name], s.axis, style, dt, color, gq(key))
      end
    end
    add("plot %s", table.concat(items, ", \\\n     "))
  end
  add("unset multiplot")
  add("unset output")
  return table.concat(L, "\n") .. "\n"
end

-- Cleanup for temporary files, closed on every exit (Lua 5.4 to-be-closed variable).
local function tempfiles()
  local list = {}
  return setmetatable(list, { __close = function(t)
    for _, p in ipairs(t) do os.remove(p) end
  end })
end

local function gnuplot_exe(opts)
  local exe = opts.gnuplot or os.getenv("HYD_GNUPLOT")
  if exe == nil or exe == "" then exe = "gnuplot" end
  return exe
end

-- Validates everything and fetches the data; raises (tagged) on misuse.
local function prepare(path, layout, runs, opts)
  local ext = check_path(path)
  check_layout(layout)
  if type(runs) ~= "table" or #runs == 0 then
    misuse("runs: expected a non-empty array of runs, got %s", type(runs))
  end
  opts = check_opts(opts, #runs)
  local names = needed_columns(layout)
  local data = {}
  for ri, run in ipairs(runs) do
    local where = #runs > 1 and fmt("runs[%d]", ri) or "run"
    check_run(run, where)
    data[ri] = { where = where, cols = fetch(run, where, names) }
    if #data[ri].cols[1] == 0 then misuse("%s: no rows to plot", where) end
  end
  -- Data: one block per run, blocks separated by two blank lines (gnuplot's `index`).
  local buf = {}
  for ri, d in ipairs(data) do
    if ri > 1 then buf[#buf + 1] = "\n\n" end
    local cols = d.cols
    for row = 1, #cols[1] do
      local fields = {}
      for i, c in ipairs(cols) do fields[i] = num(c[row], d.where, names[i], row) end
      buf[#buf + 1] = table.concat(fields, " ") .. "\n"
    end
  end
  -- The positive range of the x column (for a log axis' ticks).
  local lo, hi
  for _, d in ipairs(data) do
    for _, v in ipairs(d.cols[1]) do
      if v > 0 and v < math.huge then
        lo = lo and math.min(lo, v) or v
        hi = hi and math.max(hi, v) or v
      end
    end
  end
  return ext, opts, names, table.concat(buf), { lo, hi }
end

local function checked(path, layout, runs, opts, level)
  local ok, ext, names, data, range
  ok, ext, opts, names, data, range = pcall(prepare, path, layout, runs, opts)
  if not ok then
    if getmetatable(ext) == MISUSE then error(ext.msg, level + 1) end
    error(ext, 0)
  end
  local width = opts.width or M.default_width
  local height = opts.height or M.panel_height * #layout.panels
  return ext, opts, names, data, range, width, height
end

--- The gnuplot script plot.runs would run (data and output files named 'DATA' and
--- 'OUT'): for reading, and for specs of the figure's layout.
function M.script(path, layout, runs, opts)
  local ext, o, names, _, range, width, height = checked(path, layout, runs, opts, 2)
  return script(ext, "OUT", "DATA", layout, o, runs, names, width, height, range)
end

local function draw(path, layout, runs, opts)
  local ext, names, data, range, width, height
  ext, opts, names, data, range, width, height = checked(path, layout, runs, opts, 3)
  local ok

  -- Runtime from here on: failures return nil, message.
  local exe = gnuplot_exe(opts)
  if not os.execute("command -v " .. sq(exe) .. " >/dev/null 2>&1") then
    return nil, fmt("hyd.plot: %s (tried '%s'; override with opts.gnuplot or HYD_GNUPLOT)",
      M.install_hint, exe)
  end

  local tmp <close> = tempfiles()
  local datafile = os.tmpname(); tmp[#tmp + 1] = datafile
  local scriptfile = os.tmpname(); tmp[#tmp + 1] = scriptfile
  local logfile = os.tmpname(); tmp[#tmp + 1] = logfile

  -- gnuplot draws into a temporary file; the one writer (core.write_file) then puts
  -- it at path, atomically for a regular file, so a failure leaves path untouched.
  local out = os.tmpname(); tmp[#tmp + 1] = out
  local err

  ok, err = write_file(datafile, data)
  if not ok then return nil, "hyd.plot: cannot write data file: " .. tostring(err) end
  local text = script(ext, out, datafile, layout, opts, runs, names, width, height, range)
  ok, err = write_file(scriptfile, text)
  if not ok then return nil, "hyd.plot: cannot write gnuplot script: " .. tostring(err) end

  local cmd = fmt("%s %s", sq(exe), sq(scriptfile))
  local okx, how, code = os.execute(cmd .. " >" .. sq(logfile) .. " 2>&1")
  local log = summarize(read_all(logfile), scriptfile)
  if not okx then
    return nil, fmt("hyd.plot: `%s` failed (%s %s)%s", cmd, tostring(how), tostring(code),
      log ~= "" and (": " .. log) or "")
  end
  if (file_size(out) or 0) == 0 then
    return nil, fmt("hyd.plot: `%s` produced no output%s", cmd,
      log ~= "" and (": " .. log) or "")
  end
  local wok, werr, errno = require("hyd.core").write_file(path, read_all(out), "hyd.plot")
  if not wok then
    if errno == 2 or errno == 20 then   -- ENOENT, ENOTDIR: the directory is missing
      return nil, fmt("hyd.plot: cannot write in directory '%s' (%s); create it first",
        dirname(path), werr)
    end
    return nil, "hyd.plot: " .. werr
  end
  return path
end

--- Plots one run into path (.png or .svg) with layout; returns path, or nil, message.
function M.run(run, path, layout, opts)
  local ok, err = draw(path, layout, { run }, opts)  -- not a tail call: error levels
  if ok then return ok end
  return nil, err
end

--- Plots several runs overlaid (key labels from opts.labels, else "run N").
function M.runs(path, layout, runs, opts)
  local ok, err = draw(path, layout, runs, opts)
  if ok then return ok end
  return nil, err
end

-- hyd.plot(path, layout, runs [, opts]) is plot.runs.
return setmetatable(M, { __call = function(_, ...) return M.runs(...) end })
