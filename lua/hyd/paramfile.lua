-- hyd.paramfile: parameter sets as files (hyd.params.save and hyd.params.load).
--
--   params.save(p, path) -> true, or nil, message
--     Writes p as a readable Lua table literal, one field a line in the schema's
--     order (src/model/schema.c, through hyd.params.schema), each with its unit,
--     listing name and meaning as a comment (the SI unit for a set with
--     units = "si"). Numbers are the shortest text that reads back to the same
--     double (core.fmt), so a saved set loads back equal. The file goes through the
--     one writer (core.write_file): atomic, an existing file untouched on failure.
--     An invalid set raises (the same message hyd.system gives) and writes nothing.
--
--   params.load(path) -> p, or nil, message
--     Reads such a file back. It is parsed, never run: only a table literal
--     (`return { ... }`, nested tables, strings, numbers, booleans, comments) is
--     accepted, so no code in the file executes. Syntax errors and invalid values
--     are reported as "path:line: ..." (a field's line for a value it rejects).
local core = require("hyd.core")
local params = require("hyd.params")

local M = {}

local fmt = string.format

-- The set's own top-level fields, saved first in this order.
local META = { "name", "variant", "units" }

local function value_text(v)
  if type(v) == "string" then return fmt("%q", v) end
  if math.type(v) == "integer" then return tostring(v) end
  if type(v) == "number" then
    local t = core.fmt(v)
    -- a float stays a float when read back (40.0, not 40)
    if t:match("^%-?%d+$") then t = t .. ".0" end
    return t
  end
  return tostring(v)
end

-- The message validation gives, or nil (an SI set is checked in the core's units,
-- as hyd.system does).
local function problem(p)
  local ip
  if p.units == "si" then
    local ok, conv = pcall(require("hyd.units").params_from_si, p)
    if not ok then return tostring(conv) end
    ip = conv
    ip.units = nil
  elseif p.units ~= nil and p.units ~= "in-lbf" then
    return fmt("units = %s: expected \"si\" or \"in-lbf\"", value_text(p.units))
  else
    ip = params.copy(p)
    ip.units = nil
  end
  local ok, msg = params.validate(ip)
  if ok then return nil end
  return msg
end

-- Appends to L the fields of p (its own fields, then each section's in the schema's
-- order, with unit, listing name and meaning as comments), indented by ind.
local KEYWORD = {}
for w in ("and break do else elseif end false for function goto if in local nil not or repeat "
    .. "return then true until while"):gmatch("%a+") do KEYWORD[w] = true end

-- A set with axes (lua/hyd/axes.lua): the shared sections, then axes = { ... } with
-- each axis's own sections, in the form it was given (by name, or a list with names).
-- only: the sections to write (nil: all); si: the units' comments in SI.
local function axes_lines(p, ind, L, si)
  local per_axis = require("hyd.axes").per_axis
  local list, keys = #p.axes > 0, {}
  for k in pairs(p.axes) do keys[#keys + 1] = k end
  table.sort(keys, function(a, b)
    if list then return a < b end
    return tostring(a) < tostring(b)
  end)
  L[#L + 1] = ind .. "axes = {"
  for _, k in ipairs(keys) do
    L[#L + 1] = list and ind .. "  {" or fmt("%s  %s = {", ind, k)
    M.param_lines(p.axes[k], ind .. "    ", L, per_axis, si)
    L[#L + 1] = ind .. "  },"
  end
  L[#L + 1] = ind .. "},"
end

function M.param_lines(p, ind, L, only, si)
  if si == nil then si = p.units == "si" end
  for _, k in ipairs(META) do
    if p[k] ~= nil then L[#L + 1] = fmt("%s%s = %s,", ind, k, value_text(p[k])) end
  end
  local multi = only == nil and type(p.axes) == "table"
  if multi then only = {} for _, s in ipairs(require("hyd.axes").shared_sections) do only[s] = true end end
  local section, sub   -- the section and sub-table (piping.supply = { ... }) open
  for _, row in ipairs(params.schema) do
    if (only and not only[row.section]) or p[row.section] == nil then goto next end
    local v = params.get(p, row.section, row.key)
    local s, leaf = row.key:match("^([^.]+)%.(.+)$")
    if sub and (row.section ~= section or s ~= sub) then
      L[#L + 1] = ind .. "  },"
      sub = nil
    end
    if row.section ~= section then
      if section then L[#L + 1] = ind .. "}," end
      section = row.section
      L[#L + 1] = fmt("%s%s = {", ind, section)
    end
    if v ~= nil then
      local listing = row.listing ~= "-" and (", " .. row.listing) or ""
      if s and s ~= sub then
        sub = s
        -- "return" is a Lua keyword: ["return"] keeps the file a Lua table literal
        L[#L + 1] = fmt(KEYWORD[s] and "%s  [%q] = {" or "%s  %s = {", ind, s)
      end
      -- a table field (valve.lap, valve.flow_curve) as its literal on one line
      local text = type(v) == "table" and M.literal(v, ""):gsub("\n%s*", " "):gsub(", }", " }")
        or value_text(v)
      L[#L + 1] = fmt("%s  %s%s = %s,  -- [%s]%s: %s", ind, sub and "  " or "", leaf or row.key,
        text, si and row.si_unit or row.unit, listing, row.meaning)
    end
    ::next::
  end
  if sub then L[#L + 1] = ind .. "  }," end
  if section then L[#L + 1] = ind .. "}," end
  if multi then axes_lines(p, ind, L, si) end
  return L
end

-- A plain value (number, string, boolean, nested tables with string keys or an
-- array part) as a table literal the reader below accepts, keys sorted.
function M.literal(v, ind)
  ind = ind or ""
  if type(v) ~= "table" then
    if type(v) == "number" and (v ~= v or v == math.huge or v == -math.huge) then
      error("hyd.paramfile.literal: a non-finite number cannot be written", 2)
    end
    return value_text(v)
  end
  local keys, n = {}, #v
  for k in pairs(v) do
    if not (math.type(k) == "integer" and k >= 1 and k <= n) then keys[#keys + 1] = tostring(k) end
  end
  table.sort(keys)
  if n == 0 and #keys == 0 then return "{}" end
  local L = { "{" }
  for i = 1, n do L[#L + 1] = fmt("%s  %s,", ind, M.literal(v[i], ind .. "  ")) end
  for _, k in ipairs(keys) do
    local name = k:match("^[%a_][%w_]*$") and k or fmt("[%q]", k)
    L[#L + 1] = fmt("%s  %s = %s,", ind, name, M.literal(v[k], ind .. "  "))
  end
  L[#L + 1] = ind .. "}"
  return table.concat(L, "\n")
end

function M.save(p, path)
  if type(p) ~= "table" then error("hyd.params.save: params must be a table, got " .. type(p), 2) end
  if type(path) ~= "string" then error("hyd.params.save: path must be a string, got " .. type(path), 2) end
  local msg = problem(p)
  if msg then error("hyd.params.save: " .. msg, 2) end
  local L = { "-- hydlua parameter set (hyd.params.save; read it with hyd.params.load).",
    "-- Units: " .. (p.units == "si" and "SI" or "the listing's inch, lbf, second")
      .. ", as each comment says.",
    "return {" }
  M.param_lines(p, "  ", L)
  L[#L + 1] = "}"
  local ok, err = core.write_file(path, table.concat(L, "\n") .. "\n", "hyd.params.save")
  if not ok then return nil, err end
  return true
end

-- --- the reader: a table literal, tokenised and parsed, never executed -----------

local Bad = {}
local function bad(line, msg, ...) error(setmetatable({ line = line, msg = fmt(msg, ...) }, Bad), 0) end

-- Tokens: { kind, text, line } with kind "name", "string", "number", or the
-- punctuation itself ("{", "}", "=", ",", ";", "[", "]", "-").
local function tokens(src)
  local out, i, line, n = {}, 1, 1, #src
  while i <= n do
    local c = src:sub(i, i)
    if c == "\n" then line = line + 1; i = i + 1
    elseif c:match("%s") then i = i + 1
    elseif src:sub(i, i + 1) == "--" then
      local open = src:match("^%[(=*)%[", i + 2)
      if open then
        local close = "]" .. open .. "]"
        local j = src:find(close, i, true)
        if not j then bad(line, "unfinished long comment") end
        for _ in src:sub(i, j):gmatch("\n") do line = line + 1 end
        i = j + #close
      else
        local j = src:find("\n", i, true)
        i = j or n + 1
      end
    elseif c:match("[%a_]") then
      local w = src:match("^[%w_]+", i)
      out[#out + 1] = { "name", w, line }
      i = i + #w
    elseif c:match("%d") or (c == "." and src:sub(i + 1, i + 1):match("%d")) then
      local w = src:match("^[%w%.]+", i)
      if w:match("[eE]$") then w = src:match("^[%w%.]+[%+%-]?%d*", i) end
      out[#out + 1] = { "number", w, line }
      i = i + #w
    elseif c == '"' or c == "'" then
      local j = i + 1
      while true do
        local d = src:sub(j, j)
        if d == "" or d == "\n" then bad(line, "unfinished string") end
        if d == "\\" then j = j + 2
        elseif d == c then break
        else j = j + 1 end
      end
      -- A lone string constant: loading it runs nothing but the constant.
      local f = load("return " .. src:sub(i, j), "=string", "t", {})
      local ok, s = pcall(f or error)
      if not (f and ok and type(s) == "string") then bad(line, "malformed string %s", src:sub(i, j)) end
      out[#out + 1] = { "string", s, line }
      i = j + 1
    elseif c:match("[{}=,;%[%]%-]") then
      out[#out + 1] = { c, c, line }
      i = i + 1
    else
      bad(line, "unexpected character '%s' (only a table literal is read)", c)
    end
  end
  out[#out + 1] = { "eof", "end of file", line }
  return out
end

local function parse(src)
  local toks, pos = tokens(src), 1
  local lines = {}       -- "section.key" -> its line
  local function peek() return toks[pos] end
  local function take(kind)
    local t = toks[pos]
    if t[1] ~= kind then bad(t[3], "expected '%s' near '%s'", kind, t[2]) end
    pos = pos + 1
    return t
  end
  local value
  -- prefix: nil at the top, else the path of the table ("valve", "axes.aileron.valve",
  -- "axes.1"): every field's line is kept by its path, for messages.
  local function tbl(prefix)
    take("{")
    local t, n = {}, 0
    while peek()[1] ~= "}" do
      local tk = peek()
      local key
      if tk[1] == "name" and toks[pos + 1][1] == "=" then
        key = tk[2]; pos = pos + 1
      elseif tk[1] == "[" then
        pos = pos + 1
        key = take("string")[2]
        take("]")
      end
      if key ~= nil then
        take("=")
        if t[key] ~= nil then bad(tk[3], "field '%s' given twice", key) end
        local path = prefix and (prefix .. "." .. key) or key
        lines[path] = tk[3]
        t[key] = value(path)
      else
        if tk[1] ~= "{" and tk[1] ~= "string" and tk[1] ~= "number" and tk[1] ~= "-"
            and not (tk[1] == "name" and (tk[2] == "true" or tk[2] == "false")) then
          bad(tk[3], "expected a field name near '%s'", tk[2])
        end
        n = n + 1
        local path = prefix and (prefix .. "." .. n) or tostring(n)
        lines[path] = tk[3]
        t[n] = value(path)
      end
      local sep = peek()[1]
      if sep == "," or sep == ";" then pos = pos + 1
      elseif sep ~= "}" then bad(peek()[3], "expected ',' or '}' near '%s'", peek()[2]) end
    end
    take("}")
    return t
  end
  function value(prefix)
    local tk = peek()
    if tk[1] == "{" then return tbl(prefix) end
    pos = pos + 1
    if tk[1] == "string" then return tk[2] end
    local sign = 1
    if tk[1] == "-" then sign, tk = -1, take("number") end
    if tk[1] == "number" then
      local v = tonumber(tk[2])
      if not v then bad(tk[3], "malformed number '%s'", tk[2]) end
      return sign * v
    end
    if tk[1] == "name" and sign == 1 then
      if tk[2] == "true" then return true elseif tk[2] == "false" then return false end
    end
    bad(tk[3], "expected a number, string, boolean or table near '%s' (only a table literal is read)", tk[2])
  end
  if peek()[1] == "name" and peek()[2] == "return" then pos = pos + 1 end
  local t = tbl(nil)
  if peek()[1] ~= "eof" then bad(peek()[3], "expected the end of the file after the table, got '%s'", peek()[2]) end
  return t, lines
end

-- Reads a table-literal file (as M.literal writes): t, lines (field path -> line),
-- or nil, "path:line: message". Misuse (a non-string path) raises.
function M.read(path, who)
  if type(path) ~= "string" then error(who .. ": path must be a string, got " .. type(path), 3) end
  if path:find("\0", 1, true) then error(who .. ": path contains a NUL byte", 3) end
  local f, err = io.open(path, "rb")
  if not f then return nil, who .. ": " .. err end
  local src = f:read("a")
  f:close()
  if not src then return nil, who .. ": " .. path .. ": cannot read" end
  local ok, t, lines = pcall(parse, src)
  if not ok then
    if getmetatable(t) == Bad then return nil, fmt("%s: %s:%d: %s", who, path, t.line, t.msg) end
    error(t, 0)
  end
  return t, lines
end

function M.load(path)
  local p, lines = M.read(path, "hyd.params.load")
  if not p then return nil, lines end
  local msg = problem(p)
  if msg then
    -- the line of the first field the message names (or of the nearest table
    -- around it); a list of axes is named by the axes' names ("axes.aileron")
    if type(p.axes) == "table" then
      local named = {}   -- not added to lines while pairs() walks it
      for i, a in ipairs(p.axes) do
        if type(a) == "table" and type(a.name) == "string" then
          local from = "axes." .. i
          for k, l in pairs(lines) do
            if k == from or k:sub(1, #from + 1) == from .. "." then
              named["axes." .. a.name .. k:sub(#from + 1)] = l
            end
          end
        end
      end
      for k, l in pairs(named) do lines[k] = l end
    end
    local line = 1
    for name in msg:gmatch("[%a_][%w_]*%.[%a_][%w_%.]*") do
      name = name:gsub("%.$", "")
      while name:find(".", 1, true) and not lines[name] do name = name:gsub("%.[^.]*$", "") end
      if lines[name] and name:find(".", 1, true) then line = lines[name]; break end
    end
    if line == 1 then
      local first = msg:match("^[%a ]-([%a_]+)")
      line = first and lines[first] or 1
    end
    return nil, fmt("hyd.params.load: %s:%d: %s", path, line, msg)
  end
  return p
end

return M
