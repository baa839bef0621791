-- hyd.signal: command signals. The signals themselves live in C (hyd.core,
-- src/lua/l_signal.c, src/sim/signal.c): immutable expression trees evaluated
-- without calling back into Lua, that tell the solver where their breakpoints
-- are. This file adds the part that is naturally Lua: reading a table from
-- a CSV file.
--
-- Leaves (each 0 before it starts unless noted; times in s, frequencies in Hz):
--   S.const(v)           v at all times
--   S.step(t0)           ACSL STEP: 0 before t0, 1 from t0
--   S.ramp(t0)           ACSL RAMP: 0 before t0, t - t0 after
--   S.pulse{t0, width, amp = 1}
--                        amp on [t0, t0 + width); width > 0
--   S.sine{amp = 1, freq_hz, phase = 0, t0 = 0}
--                        amp*sin(2 pi freq_hz (t - t0) + phase) from t0; phase in
--                        radians; freq_hz >= 0. Breakpoint: t0.
--   S.square{amp = 1, freq_hz, duty = 0.5, t0 = 0}
--                        from t0, +amp for the first `duty` of each period, -amp
--                        for the rest; freq_hz > 0, 0 < duty < 1. Breakpoints at
--                        every edge: infinitely many (sig:periodic() is true).
--   S.chirp{amp = 1, f0_hz, f1_hz, t0 = 0, t1, mode = "linear" | "log"}
--                        amp*sin(phase) on [t0, t1), 0 outside; the instantaneous
--                        frequency goes from f0_hz at t0 to f1_hz at t1, linearly or
--                        exponentially ("log": both > 0). Breakpoints: t0, t1.
--   S.table{{t, v}, ...} piecewise linear through the knots, held at the ends;
--                        times non-decreasing (a repeated time makes a jump: the
--                        later knot holds from that time). Breakpoints: the knots.
--   S.table.from_csv(path [, tcol [, vcol]])
--                        the same from two columns of a CSV file (by 1-based index
--                        or header name; `x` matches a header field `x [in]`;
--                        defaults 1 and 2). Returns the signal, or nil and a message.
-- Option tables take names or positions in the order shown: S.pulse{0.2, 0.5, 0.3}
-- is S.pulse{t0 = 0.2, width = 0.5, amp = 0.3}. Unknown keys are errors.
--
-- Combinators (each returns a new signal):
--   a + b, a - b, a * b, -a   numbers on either side
--   sig:clamp(lo, hi)    min(max(sig, lo), hi); nil for no bound. Where a piecewise-
--                        linear input crosses a bound is a breakpoint; a curved
--                        input (sine, chirp) gets corners the solver steps over.
--   sig:delay(dt)        sig(t - dt), dt >= 0, breakpoints moved by dt.
--   sig:rate_limit(r)    sig with its slope limited to +-r per second, starting at
--                        rest on sig: exactly y' = r sign(sig - y), y = sig while it
--                        can follow. Only for piecewise-linear inputs (no sine,
--                        chirp or product of two varying signals); the corners
--                        where it starts and stops slewing are breakpoints. The
--                        trajectory is computed once, when the signal is built
--                        (for a square wave: its first 100000 edges, ~25 ms and a
--                        few MB; past them it is walked on at each evaluation).
--   S.fn(function(t) return v end [, { breakpoints = { t1, ... }, max_step = h }])
--                        the escape hatch (src/lua/l_command.c): sys:simulate{
--                        command = f } calls the function through a protected call
--                        at every right-hand-side evaluation (see bench/). The solver
--                        cannot see its corners, so in open loop its steps are capped
--                        at max_step (default: the run's output_dt), and it stops at
--                        each declared breakpoint, seeing the left limit there as at
--                        a signal's: declare the times where f jumps. Without options
--                        S.fn returns f itself; with them a hyd.Fn, callable as f,
--                        with fn:breakpoints() and fn:max_step(). It does not combine
--                        with + - *; call C signals inside it instead:
--                        S.fn(function(t) return base(t)^2 end).
--
-- A signal is called for its value, sig(t), prints as its expression
-- (tostring; it reads back as Lua), sig:breakpoints([t_end [, limit]]) returns
-- its sorted breakpoint times (t_end is required for a periodic signal; more
-- than limit, default 100000, is an error), sig:periodic() tells whether it has
-- infinitely many. The solver never lists them: it asks for the next one as it
-- goes, and refuses at once a signal with more before t_end than max_steps. Arguments must be finite numbers;
-- strings are not coerced; errors name the function, argument, value and rule.
local core = require("hyd.core").signal

local M = {}
for k, v in pairs(core) do M[k] = v end

-- --- table and table.from_csv ------------------------------------------------

local function split(line)
  local out = {}
  for field in (line .. ","):gmatch("([^,]*),") do
    field = field:match("^%s*(.-)%s*$")
    out[#out + 1] = field:match('^"(.*)"$') or field
  end
  return out
end

-- The 1-based index of column `col` (a number or a header name), or nil, message.
local function column(col, header, nfields, what)
  if math.type(col) == "integer" then
    if col < 1 or col > nfields then
      return nil, string.format("%s = %d is outside the %d columns", what, col, nfields)
    end
    return col
  end
  if not header then
    return nil, string.format("%s = %q names a column, but the file has no header", what, col)
  end
  for i, name in ipairs(header) do
    if name == col or name:match("^(.-)%s*%[") == col then return i end
  end
  return nil, string.format("%s = %q: no such column (header: %s)", what, col,
    table.concat(header, ", "))
end

local function from_csv(path, tcol, vcol)
  if type(path) ~= "string" then
    error("hyd.signal.table.from_csv: path must be a string, got " .. type(path), 2)
  end
  if path:find("\0", 1, true) then   -- io.open would read the file named by its first part
    error("hyd.signal.table.from_csv: path must be a string without NUL bytes", 2)
  end
  tcol = tcol == nil and 1 or tcol
  vcol = vcol == nil and 2 or vcol
  for name, c in pairs { tcol = tcol, vcol = vcol } do
    if math.type(c) ~= "integer" and type(c) ~= "string" then
      error(string.format("hyd.signal.table.from_csv: %s must be a column index or name, got %s",
        name, type(c)), 2)
    end
  end
  -- I/O failures are nil, message naming the function and the path (a directory
  -- opens, and fails at the first read: "Is a directory")
  local f, err = io.open(path, "rb")
  if not f then return nil, "hyd.signal.table.from_csv: " .. err end
  local text, rerr = f:read("a")
  f:close()
  if not text then return nil, string.format("hyd.signal.table.from_csv: %s: %s", path, tostring(rerr)) end
  text = text:gsub("^\239\187\191", "")   -- a UTF-8 byte order mark (spreadsheet exports)
  local knots, header, ti, vi = {}, nil, nil, nil
  local lineno, msg = 0, nil
  for line in text:gmatch("([^\n]*)\n?") do
    lineno = lineno + 1
    line = line:gsub("\r$", "")
    if line:match("%S") and not line:match("^%s*#") then
      local fields = split(line)
      if not ti then
        local numeric = true
        for _, x in ipairs(fields) do
          if not tonumber(x) then numeric = false end
        end
        if not numeric then header = fields end
        ti, msg = column(tcol, header, #fields, "tcol")
        if ti then vi, msg = column(vcol, header, #fields, "vcol") end
        if not (ti and vi) then break end
        if header then goto continue end
      end
      local t, v = tonumber(fields[ti]), tonumber(fields[vi])
      if not (t and v) then
        msg = string.format("line %d: expected numbers in columns %d and %d, got %q", lineno,
          ti, vi, line)
        break
      end
      knots[#knots + 1] = { t, v }
    end
    ::continue::
  end
  if not msg and #knots == 0 then msg = "no data rows" end
  if msg then return nil, string.format("hyd.signal.table.from_csv: %s: %s", path, msg) end
  local ok, sig = pcall(core.table, knots)
  if not ok then
    return nil, string.format("hyd.signal.table.from_csv: %s: %s", path,
      tostring(sig):gsub("^.-hyd%.signal%.table: ", ""))
  end
  return sig
end

M.table = setmetatable({ from_csv = from_csv }, {
  __call = function(_, knots) return core.table(knots) end,
})

return M
