-- .luacheckrc: luacheck over lua/, scripts/, bench/, tools/, types/ and the specs (issue 18);
-- run by ctest (tests/luacheck.sh) when luacheck (Debian lua-check) is installed.
std = "lua54"
max_line_length = false
files["tests/spec"] = { std = "+busted" }
files["tests/fixtures"] = { std = "+busted" }
-- LuaLS definition files (types/, tools/luals.lua writes one): stubs whose
-- arguments and class tables only the language server reads.
files["types"] = { unused = false }
