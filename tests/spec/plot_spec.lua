-- plot_spec.lua: hyd.plot and hyd.figures against a fake run (sines; no C core needed):
-- PNG size and content, SVG series, atomic output, missing/failing gnuplot, misuse.
local plot = require("hyd.plot")
local figures = require("hyd.figures")

-- The columns a real run has (DESIGN.md "Public contract") and their units.
local ORDER = { "t", "ycmd", "yv", "y", "x", "xdot", "xddot", "xg", "pcap", "prod", "pacc",
  "qcap", "qrod", "qsup", "qret", "qcapg", "qrodg", "qsupg", "qretg", "ql", "stuck" }
local UNITS = { t = "s", ycmd = "-", yv = "-", y = "-", x = "in", xdot = "in/s",
  xddot = "in/s^2", xg = "g", pcap = "psig", prod = "psig", pacc = "psig", qcap = "in^3/s",
  qrod = "in^3/s", qsup = "in^3/s", qret = "in^3/s", qcapg = "gpm", qrodg = "gpm",
  qsupg = "gpm", qretg = "gpm", ql = "in^3/s", stuck = "-" }

-- A fake run with the run methods plot uses: column i is a sine of its own frequency.
local function fake_run(n, phase)
  n, phase = n or 1501, phase or 0
  local cols = {}
  for i, name in ipairs(ORDER) do
    local c = {}
    for k = 1, n do
      local t = (k - 1) * 1.5 / (n - 1)
      c[k] = name == "t" and t or (10 * i) * math.sin(2 * math.pi * (i / 3) * t + phase) + 5 * i
    end
    cols[name] = c
  end
  local run = {}
  function run.columns() return { table.unpack(ORDER) } end
  function run.get(_, name) return cols[name] end
  function run.unit(_, name) return UNITS[name] end
  return run
end

local function sh_quote(s) return "'" .. s:gsub("'", "'\\''") .. "'" end

local function read(p)
  local f = assert(io.open(p, "rb"))
  local s = f:read("a")
  f:close()
  return s
end

local function write(p, s)
  local f = assert(io.open(p, "wb"))
  f:write(s)
  f:close()
end

local function exists(p)
  local f = io.open(p, "rb")
  if f then f:close() end
  return f ~= nil
end

local function listdir(d)
  local names = {}
  local h = assert(io.popen("ls -A " .. sh_quote(d)))
  for line in h:lines() do names[#names + 1] = line end
  h:close()
  table.sort(names)
  return names
end

-- PNG IHDR: signature (8) + length (4) + "IHDR" (4), then width, height big-endian.
local function png_size(p)
  local s = read(p)
  assert.equal("\137PNG\r\n\26\n", s:sub(1, 8))
  assert.equal("IHDR", s:sub(13, 16))
  return string.unpack(">I4>I4", s, 17)
end

local function hex_rgb(hex)
  return tonumber(hex:sub(2, 3), 16), tonumber(hex:sub(4, 5), 16), tonumber(hex:sub(6, 7), 16)
end

-- Blank check. Lua has no zlib, so the PNG is decoded by gnuplot itself (libgd's reader:
-- `plot 'f.png' binary filetype=png with rgbimage` into `set table` lists every pixel as
-- "x y r g b a"; y = 0 is the bottom row). Per panel band, count the pixels inside the
-- plot frame's x span that have the colour of series 1 (blue, #0072b2) and series 2
-- (vermillion, #d55e00), with a tolerance for antialiasing. A drawn curve gives
-- thousands; a blank image gives none; the key's line samples alone give < 100.
local function series_pixels(png, dir, w, h, npanels)
  local gp, tab = dir .. "/px.gp", dir .. "/px.txt"
  write(gp, "set table ARG2\nplot ARG1 binary filetype=png with rgbimage\nunset table\n")
  assert(os.execute("gnuplot -c " .. sh_quote(gp) .. " " .. sh_quote(png) .. " "
    .. sh_quote(tab) .. " 2>/dev/null"))
  local blue, red = {}, {}
  for k = 1, npanels do blue[k], red[k] = 0, 0 end
  local x0, x1 = 0.15 * w, 0.85 * w   -- inside the frame: no tic labels, no axis labels
  for line in io.lines(tab) do
    local x, y, r, _, b = line:match("^%s*(%d+)%s+(%d+)%s+(%d+)%s+(%d+)%s+(%d+)")
    if x then
      x, y, r, b = tonumber(x), tonumber(y), tonumber(r), tonumber(b)
      if x >= x0 and x <= x1 then
        local k = npanels - (y * npanels // h)
        if b - r > 60 and b > 120 then blue[k] = blue[k] + 1
        elseif r - b > 60 and r > 120 then red[k] = red[k] + 1 end
      end
    end
  end
  os.remove(gp); os.remove(tab)
  return blue, red
end

-- SVG: gnuplot wraps plot element N of panel p (a, b, ...) in <g id="gnuplot_plot_Np">;
-- its <path stroke='rgb(...)'> holds the key sample (one segment) then the curve.
-- Returns, per group id, the number of line-to commands in paths of the given colours.
local function svg_series(svg, colors)
  local want = {}
  for _, hex in ipairs(colors) do
    local r, g, b = hex_rgb(hex)
    want[string.format("%d,%d,%d", r, g, b)] = true
  end
  local groups, order = {}, {}
  local pos = 1
  while true do
    local s, e, id = svg:find('<g id="(gnuplot_plot_%d+%a+)"', pos)
    if not s then break end
    local nexts = svg:find('<g id="gnuplot_plot_', e + 1) or #svg
    local chunk = svg:sub(e + 1, nexts - 1)
    local n = 0
    for r, g, b, d in chunk:gmatch("<path stroke='rgb%(%s*(%d+),%s*(%d+),%s*(%d+)%)'%s+d='([^']*)'") do
      if want[r .. "," .. g .. "," .. b] then
        for _ in d:gmatch("L") do n = n + 1 end
      end
    end
    groups[id] = n
    order[#order + 1] = id
    pos = nexts
  end
  return groups, order
end

local function count(t) local n = 0 for _ in pairs(t) do n = n + 1 end return n end

local LAYOUT2 = { panels = { { title = "one", left = { "ycmd" }, right = { "x" } } } }

describe("hyd.plot", function()
  local dir

  before_each(function()
    dir = os.tmpname()
    os.remove(dir)
    assert(os.execute("mkdir " .. sh_quote(dir)))
  end)

  after_each(function()
    if dir and dir:match("^/tmp/") then os.execute("rm -rf " .. sh_quote(dir)) end
  end)

  describe("PNG", function()
    it("has the requested size", function()
      local path = dir .. "/a.png"
      assert.equal(path, plot.run(fake_run(), path, figures.tm101644(2),
        { width = 640, height = 960 }))
      local w, h = png_size(path)
      assert.equal(640, w)
      assert.equal(960, h)
    end)

    it("defaults to 900 wide and 300 pixels a panel", function()
      local path = dir .. "/d.png"
      assert(plot.run(fake_run(), path, LAYOUT2))
      local w, h = png_size(path)
      assert.equal(900, w)
      assert.equal(300, h)
    end)

    it("draws both series of every panel (decoded pixels), unlike a blank image", function()
      local path = dir .. "/case2.png"
      assert(plot.run(fake_run(), path, figures.tm101644(2)))
      local w, h = png_size(path)
      assert.same({ 900, 1500 }, { w, h })
      local blue, red = series_pixels(path, dir, w, h, 5)
      for k = 1, 5 do
        assert.is_true(blue[k] > 400, ("panel %d, left series: %d pixels"):format(k, blue[k]))
        assert.is_true(red[k] > 400, ("panel %d, right series: %d pixels"):format(k, red[k]))
      end
      -- The control: the same counter finds nothing in a blank PNG gnuplot makes.
      local blank = dir .. "/blank.png"
      write(dir .. "/blank.gp", ("set terminal pngcairo size %d,%d\nset output '%s'\n"
        .. "unset border; unset tics; unset key\nplot [0:1][0:1] NaN notitle\n"):format(w, h, blank))
      assert(os.execute("gnuplot " .. sh_quote(dir .. "/blank.gp") .. " 2>/dev/null"))
      local bb, br = series_pixels(blank, dir, w, h, 5)
      for k = 1, 5 do
        assert.equal(0, bb[k])
        assert.equal(0, br[k])
      end
    end)

    it("leaves no temporary files behind", function()
      -- /tmp is shared with other processes: track the names plot asks for instead.
      local made, tmpname = {}, os.tmpname
      os.tmpname = function() local p = tmpname() made[#made + 1] = p return p end -- luacheck: ignore 122
      local ok, res = pcall(plot.run, fake_run(), dir .. "/a.png", LAYOUT2)
      os.tmpname = tmpname -- luacheck: ignore 122
      assert(ok, res)
      assert(res)
      assert.same({ "a.png" }, listdir(dir))
      assert.is_true(#made >= 2)
      for _, p in ipairs(made) do assert.is_false(exists(p), p) end
    end)
  end)

  describe("SVG", function()
    it("has one series group per variable, each with the whole curve", function()
      local path = dir .. "/a.svg"
      local n = 301
      assert(plot.run(fake_run(n), path, figures.tm101644(1)))
      local svg = read(path)
      local groups, order = svg_series(svg, { plot.colors[1], plot.colors[2] })
      assert.equal(10, #order)
      for _, p in ipairs({ "a", "b", "c", "d", "e" }) do
        for i = 1, 2 do
          local id = ("gnuplot_plot_%d%s"):format(i, p)
          -- n points: n - 1 segments of the curve + 1 of the key sample
          assert.equal(n, groups[id], id)
        end
      end
    end)

    it("overlays runs, one group per run and variable, labelled", function()
      local path = dir .. "/b.svg"
      assert(plot.runs(path, figures.tm101644(3), { fake_run(201), fake_run(101, 1) },
        { labels = { "before", "after" } }))
      local svg = read(path)
      local groups, order = svg_series(svg, { plot.colors[1], plot.colors[2] })
      assert.equal(20, #order)
      assert.equal(201, groups.gnuplot_plot_1a)   -- run 1 ycmd
      assert.equal(101, groups.gnuplot_plot_3a)   -- run 2 ycmd
      assert.truthy(svg:find(">before: ycmd (left)<", 1, true))
      assert.truthy(svg:find(">after: x (right)<", 1, true))
      assert.equal(0, count({}))
    end)

    it("labels the axes name [unit] unless the layout says otherwise", function()
      local path = dir .. "/c.svg"
      assert(plot.run(fake_run(11), path, { title = "T<&>", panels = {
        { left = { "qcapg" }, right = { "pcap" }, right_label = "cap pressure" } } }))
      local svg = read(path)
      assert.truthy(svg:find(">qcapg [gpm]<", 1, true))
      assert.truthy(svg:find(">cap pressure<", 1, true))
      assert.truthy(svg:find(">t [s]<", 1, true))
      assert.truthy(svg:find(">T&lt;&amp;", 1, true))
    end)
  end)

  describe("runtime failures return nil, message", function()
    it("a missing gnuplot (opts.gnuplot) gives the install hint, old file untouched", function()
      local path = dir .. "/a.png"
      write(path, "old")
      local ok, msg = plot.run(fake_run(), path, LAYOUT2, { gnuplot = "/nonexistent" })
      assert.is_nil(ok)
      assert.truthy(msg:find("gnuplot not found: install it with `apt-get install gnuplot-nox`",
        1, true))
      assert.equal("old", read(path))
      assert.same({ "a.png" }, listdir(dir))
    end)

    it("a missing gnuplot (HYD_GNUPLOT) gives the install hint", function()
      -- The child is the interpreter running the specs: plot.lua needs hyd.core
      -- (the one writer), which a sanitizer build's lua5.4 child could load only
      -- with LD_PRELOAD, and hydlua has preloaded.
      local lua = package.preload["hyd.core"] and require("helpers").quote(require("helpers").HYDLUA)
        or "lua5.4"
      if lua == "lua5.4" and not os.execute("command -v lua5.4 >/dev/null 2>&1") then
        pending("no lua5.4") return
      end
      local path = dir .. "/a.png"
      write(path, "old")
      local code = ([[
        local plot = require("hyd.plot")
        local run = { columns = function() return { "t", "a" } end,
                      get = function() return { 0, 1 } end }
        local ok, msg = plot.run(run, %q, { panels = { { left = { "a" } } } })
        io.write(tostring(ok), "|", msg)]]):format(path)
      local h = io.popen("HYD_GNUPLOT=/nonexistent LUA_PATH=" .. sh_quote(package.path)
        .. " LUA_CPATH=" .. sh_quote(package.cpath)
        .. " " .. lua .. " -e " .. sh_quote(code) .. " 2>&1")
      local out = h:read("a")
      h:close()
      assert.truthy(out:find("^nil|"), out)
      assert.truthy(out:find("apt-get install gnuplot-nox", 1, true), out)
      assert.truthy(out:find("/nonexistent", 1, true), out)
      assert.equal("old", read(path))
    end)

    it("a failing gnuplot reports the command and its stderr, old file untouched", function()
      local fake = dir .. "/gnuplot"
      write(fake, "#!/bin/sh\necho 'line 7: simulated failure' >&2\nexit 3\n")
      assert(os.execute("chmod +x " .. sh_quote(fake)))
      local path = dir .. "/a.svg"
      write(path, "old")
      local ok, msg = plot.run(fake_run(), path, LAYOUT2, { gnuplot = fake })
      assert.is_nil(ok)
      assert.truthy(msg:find(fake, 1, true), msg)
      assert.truthy(msg:find("exit 3", 1, true), msg)
      assert.truthy(msg:find("line 7: simulated failure", 1, true), msg)
      assert.equal("old", read(path))
      assert.same({ "a.svg", "gnuplot" }, listdir(dir))
    end)

    it("gnuplot's own error message comes through", function()
      -- no finite value: gnuplot cannot make a range ("x range is invalid")
      local run = { columns = function() return { "t", "a" } end,
                    get = function(_, n) return n == "t" and { 0, 1 } or { 0 / 0, 0 / 0 } end }
      local ok, msg = plot.run(run, dir .. "/a.png", { panels = { { left = { "a" } } } })
      assert.is_nil(ok)
      assert.truthy(msg:find("gnuplot", 1, true), msg)
      assert.truthy(msg:find("range", 1, true), msg)
      assert.same({}, listdir(dir))
    end)

    it("a missing directory is reported, not created", function()
      local ok, msg = plot.run(fake_run(), dir .. "/no/such/a.png", LAYOUT2)
      assert.is_nil(ok)
      assert.truthy(msg:find("directory '" .. dir .. "/no/such'", 1, true), msg)
      assert.is_false(exists(dir .. "/no"))
    end)
  end)

  describe("misuse raises", function()
    local run = fake_run(11)
    local path

    before_each(function() path = dir .. "/a.png" end)

    it("on an unknown column, naming it and the valid ones", function()
      local layout = { panels = { { left = { "ycmd" }, right = { "xx" } } } }
      assert.error_matches(function() plot.run(run, path, layout) end,
        "unknown column 'xx'.*valid columns: t ycmd yv y x xdot")
      assert.is_false(exists(path))
    end)

    it("on an unknown column in one of several runs", function()
      local short = { columns = function() return { "t", "ycmd" } end,
                      get = function() return { 0, 1 } end }
      assert.error_matches(function() plot.runs(path, LAYOUT2, { run, short }) end,
        "unknown column 'x' in runs%[2%]")
    end)

    it("on unknown option keys and bad option values", function()
      assert.error_matches(function() plot.run(run, path, LAYOUT2, { widht = 10 }) end,
        "opts: unknown option 'widht'; did you mean width?")
      assert.error_matches(function() plot.run(run, path, LAYOUT2, { width = 10.5 }) end,
        "opts.width: expected an integer")
      assert.error_matches(function() plot.run(run, path, LAYOUT2, { title = 3 }) end,
        "opts.title: expected a string")
      assert.error_matches(function()
        plot.runs(path, LAYOUT2, { run, run }, { labels = { "one" } })
      end, "opts.labels: expected 2 label")
    end)

    it("on a bad layout, naming the field", function()
      assert.error_matches(function() plot.run(run, path, nil) end, "layout: expected a table")
      assert.error_matches(function() plot.run(run, path, { panels = {} }) end,
        "layout.panels: expected a non%-empty array")
      assert.error_matches(function() plot.run(run, path, { panel = {} }) end,
        "layout: unknown key 'panel'")
      assert.error_matches(function()
        plot.run(run, path, { panels = { { left = "ycmd" } } })
      end, "layout.panels%[1%].left: expected an array of column names, got string")
      assert.error_matches(function()
        plot.run(run, path, { panels = { { left = { "x" } }, { left = { "x" }, lefft = {} } } })
      end, "layout.panels%[2%]: unknown key 'lefft'")
      assert.error_matches(function()
        plot.run(run, path, { panels = { { left = {}, right = {} } } })
      end, "layout.panels%[1%]: no series")
      assert.error_matches(function()
        plot.run(run, path, { panels = { { left = { "x" }, left_label = 1 } } })
      end, "layout.panels%[1%].left_label: expected a string")
    end)

    it("on a bad path or run, at the caller's line", function()
      assert.error_matches(function() plot.run(run, dir .. "/a.jpg", LAYOUT2) end,
        "unsupported extension, expected .png or .svg")
      assert.error_matches(function() plot.run({}, path, LAYOUT2) end,
        "run: expected a run")
      assert.error_matches(function() plot.runs(path, LAYOUT2, run) end,
        "runs: expected a non%-empty array")
      local ok, err = pcall(plot.run, run, path, {})
      assert.is_false(ok)
      assert.truthy(err:find("^hyd%.plot: layout"), err)  -- pcall: no position to add
      local ok2, err2 = pcall(function() plot.run(run, path, {}) end)
      assert.is_false(ok2)
      assert.truthy(err2:find("plot_spec.lua:%d+: hyd%.plot: layout"), err2)
    end)

    it("on non-numeric or ragged data", function()
      local bad = { columns = function() return { "t", "a" } end,
                    get = function(_, n) return n == "t" and { 0, 1 } or { 0, "x" } end }
      assert.error_matches(function() plot.run(bad, path, { panels = { { left = { "a" } } } }) end,
        "column 'a' row 2: expected a number, got string")
      local ragged = { columns = function() return { "t", "a" } end,
                       get = function(_, n) return n == "t" and { 0, 1 } or { 0 } end }
      assert.error_matches(function() plot.run(ragged, path, { panels = { { left = { "a" } } } }) end,
        "column 'a' has 1 values, 't' has 2")
    end)
  end)

  it("plots non-finite values as gaps", function()
    local run = { columns = function() return { "t", "a" } end,
                  get = function(_, n)
                    return n == "t" and { 0, 1, 2, 3 } or { 1, 0 / 0, math.huge, 2 }
                  end }
    assert(plot.run(run, dir .. "/a.png", { panels = { { left = { "a" } } } }))
  end)
end)

describe("hyd.figures", function()
  it("tm101644(case) has the paper's five panels and captions", function()
    local l = figures.tm101644(2)
    assert.equal(5, #l.panels)
    assert.equal("Figure 4a. Servovalve Command (YCMD) and Actuator Position (X) Versus Time "
      .. "for a Steep Ramp Command to the Servovalve.", l.panels[1].title)
    assert.equal("Figure 4e. Supply Pressure (PACC) and Supply Flow (QSUPG) Versus Time "
      .. "for a Steep Ramp Command to the Servovalve.", l.panels[5].title)
    local vars = {}
    for i, p in ipairs(l.panels) do vars[i] = p.left[1] .. "/" .. p.right[1] end
    assert.same({ "ycmd/x", "xdot/xg", "qcapg/pcap", "qrodg/prod", "pacc/qsupg" }, vars)
    assert.truthy(figures.tm101644(1).panels[3].title:find("^Figure 3c%. Cap Side Flow"))
    assert.truthy(figures.tm101644(3).panels[2].title:find("for a Shallow Ramp Command"))
  end)

  it("takes a custom command or none, returns fresh tables, rejects others", function()
    assert.equal("(b) Actuator Velocity (XDOT) and Acceleration (XG) Versus Time for a Sine "
      .. "Command to the Servovalve.", figures.tm101644("a Sine Command").panels[2].title)
    assert.equal("(a) Servovalve Command (YCMD) and Actuator Position (X) Versus Time",
      figures.tm101644().panels[1].title)
    local a = figures.tm101644(1)
    a.panels[1].left[1] = "yv"
    assert.equal("ycmd", figures.tm101644(1).panels[1].left[1])
    assert.error_matches(function() figures.tm101644(4) end, "case 4: expected 1, 2 or 3")
    assert.error_matches(function() figures.tm101644(true) end, "got boolean")
  end)
end)
