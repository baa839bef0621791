#!/usr/bin/env bash
# tests/luarocks.sh [SOURCE_DIR]: `luarocks make` of hydlua-scm-1.rockspec into a
# temporary tree, then `lua5.4 -e 'require "hyd"'` with that tree's paths only (and
# its hydlua), checking hyd.core and hyd come from the tree, and that the LuaLS
# definitions are in the rock's directory. Run by .ci/run; exits 77
# when luarocks (Debian luarocks) is not installed.
set -euo pipefail
cd "${1:-$(dirname "$0")/..}"
if ! command -v luarocks >/dev/null; then
  echo "luarocks.sh: luarocks not installed (apt-get install luarocks): skipped"
  exit 77
fi
tree=$(mktemp -d "${TMPDIR:-/tmp}/hydlua-rocktree.XXXXXX")
trap 'rm -rf "$tree" build.luarocks' EXIT
luarocks --lua-version 5.4 make --tree "$tree" hydlua-scm-1.rockspec >"$tree.log" 2>&1 \
  || { cat "$tree.log" >&2; rm -f "$tree.log"; echo "luarocks.sh: luarocks make failed" >&2; exit 1; }
rm -f "$tree.log"
eval "$(luarocks --lua-version 5.4 path --tree "$tree")"
check='local hyd = require "hyd"
local core = package.searchpath("hyd.core", package.cpath)
local init = package.searchpath("hyd", package.path)
assert(core and core:find(arg[1], 1, true) == 1, "hyd.core from " .. tostring(core))
assert(init and init:find(arg[1], 1, true) == 1, "hyd from " .. tostring(init))
local run = hyd.system(hyd.presets.tm101644()):simulate { command = 0.1, t_end = 0.01 }
assert(run.status == "ok")
print("luarocks.sh: hyd " .. hyd.version .. " from " .. arg[1])'
(cd / && lua5.4 -e "arg = { '$tree' }" -e "$check")
(cd / && "$tree/bin/hydlua" -e 'local hyd = require "hyd"; assert(hyd.version)')
# the FMU's binary installed beside the rock, and hyd.fmu.export finding it there
# (grep reads the whole listing: grep -q's early exit gave unzip SIGPIPE, 141 under pipefail)
(cd / && "$tree/bin/hydlua" --fmu "$tree/a.fmu" >/dev/null && unzip -l "$tree/a.fmu" | grep 'binaries/linux64/' >/dev/null)
# the LuaLS definitions in the rock's directory (README, "Editor support")
rockdir=$(luarocks --lua-version 5.4 show --tree "$tree" --rock-dir hydlua)
for f in hyd.lua hyd_tables.lua; do
  [ -f "$rockdir/luals/$f" ] || { echo "luarocks.sh: $rockdir/luals/$f not installed" >&2; exit 1; }
done
# the scenario scripts as examples, runnable from the rock's directory
[ -f "$rockdir/doc/examples/case2.lua" ] && [ -f "$rockdir/doc/MODEL.md" ] \
  || { echo "luarocks.sh: examples/docs not in $rockdir/doc" >&2; exit 1; }
