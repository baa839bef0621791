-- hyd.options: the one checker of option keys on the Lua side. The message is the
-- C checker's (core.option_error, src/lua/l_options.c), with "did you mean" from
-- the one edit distance (core.suggest, src/lua/suggest.c):
--   linearize: unknown option 'dirction'; did you mean direction?
--   linearize: unknown option 'zz' (expected one of direction, paper_assumptions, x, ycmd)
--
--   options.message(t, allowed, what [, noun]) -> nil, or the message for the first
--       key of t not in allowed (a list of names, or a set { name = true })
--   options.check(t, allowed, what [, level [, noun]]) raises that message at level
--       (default 1: the caller of the function that calls check)
--   options.suggest(name, candidates) -> "; did you mean X?" or ""
--   options.flag_error(arg, flags, usage) raises, for a script's command line:
--       unknown option '--varient'; did you mean --variant? (options: --variant ...)
local core = require("hyd.core")

local M = {}

function M.message(t, allowed, what, noun)
  return core.option_error(t, allowed, what, noun)
end

function M.check(t, allowed, what, level, noun)
  local msg = core.option_error(t, allowed, what, noun)
  if msg then error(msg, (level or 1) + 2) end
end

function M.suggest(name, candidates)
  local near = core.suggest(tostring(name), candidates)
  return near and ("; did you mean " .. near .. "?") or ""
end

function M.flag_error(a, flags, usage)
  error(string.format("unknown option '%s'%s (%s)", a, M.suggest(a, flags), usage), 0)
end

return M
