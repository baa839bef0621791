-- .luacheckrc: luacheck over lua/, scripts/, bench/ and the specs (issue 18);
-- run by ctest (tests/luacheck.sh) when luacheck (Debian lua-check) is installed.
std = "lua54"
max_line_length = false
files["tests/spec"] = { std = "+busted" }
files["tests/fixtures"] = { std = "+busted" }
