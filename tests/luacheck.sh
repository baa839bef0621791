#!/usr/bin/env bash
# tests/luacheck.sh SOURCE_DIR: luacheck (Debian lua-check) over lua/, scripts/, tools/, types/,
# bench/ and the specs with the tree's .luacheckrc; fails on any warning. Exits 77
# (ctest: skipped) when luacheck is not installed.
set -euo pipefail
cd "$1"
if ! command -v luacheck >/dev/null; then
  echo "luacheck.sh: luacheck not installed (apt-get install lua-check): skipped"
  exit 77
fi
exec luacheck --no-color --formatter plain --codes lua scripts bench tools types tests/spec tests/fixtures
