#!/usr/bin/env bash
# tests/valgrind.sh [BUILD_DIR]: valgrind memcheck over the three case scripts,
# one script of failure paths (solver failure, an erroring command function, closed
# objects) and the C tests of the core's failure paths (tests/c/test_robust.c,
# tests/c/test_oom.c),
# each in a scratch directory. Fails unless every run reports 0 errors
# and no definitely-lost bytes; prints one line per run. BUILD_DIR defaults to
# ./build (a Release build: valgrind does not mix with the sanitizer build).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
hydlua=$build/hydlua
[[ -x $hydlua ]] || { echo "valgrind.sh: no $hydlua (build first)" >&2; exit 1; }
command -v valgrind >/dev/null || { echo "valgrind.sh: valgrind not installed" >&2; exit 1; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Failure paths: what the case scripts do not reach.
cat >"$work/failures.lua" <<'EOF'
local hyd = require "hyd"
local S = hyd.signal
local sys = hyd.system(hyd.presets.tm101644())
local cmd = 0.3 * (S.step(0.2) - S.step(0.7))
local run = sys:simulate { command = cmd, t_end = 1, solver = { max_steps = 10 } }
assert(run.status == "failed", "max_steps = 10 should fail")
run = sys:simulate { command = cmd, t_end = 1, solver = { rtol = 1e-300 } }
assert(run.status == "failed")
local ok = pcall(sys.simulate, sys, { command = function(t)
  if t > 0.3 then error("boom") end
  return 0.3
end, t_end = 1 })
assert(not ok)
ok = pcall(sys.simulate, sys, { command = function() return nil end, t_end = 1 })
assert(not ok)
ok = pcall(sys.simulate, sys, { command = cmd, t_end = -1 })
assert(not ok)
ok = pcall(hyd.system, (function() local p = hyd.presets.tm101644(); p.actuator.bore = 0 / 0; return p end)())
assert(not ok)
do
  local r <close> = sys:simulate { command = cmd, t_end = 0.5 }
  assert(#r == 1001)
  -- an I/O failure is nil, message (the one writer), not an error
  assert(r:write_csv("/nonexistent/dir/x.csv") == nil)
end
local lin = sys:linearize { x = 8.5, paper_assumptions = true }
lin:bode { 1, 10, 100 }
sys:close()
assert(not pcall(sys.simulate, sys, { command = cmd }))
collectgarbage()
print("failures.lua: ok")
EOF

status=0
run_one() {
  local name=$1; shift
  local dir=$work/$name log=$work/$name.vg
  mkdir -p "$dir"
  local rc=0
  (cd "$dir" && valgrind --leak-check=full --errors-for-leak-kinds=definite \
      --error-exitcode=1 --log-file="$log" "$@" >"$dir/stdout" 2>"$dir/stderr") || rc=$?
  local errors lost
  errors=$(sed -n 's/.*ERROR SUMMARY: \([0-9,]*\) errors.*/\1/p' "$log" | tail -1)
  lost=$(sed -n 's/.*definitely lost: \([0-9,]*\) bytes.*/\1/p' "$log" | tail -1)
  echo "valgrind: $name: exit $rc, ${errors:-?} errors, definitely lost: ${lost:-0} bytes"
  if [[ $rc -ne 0 || ${errors:-x} != 0 || ${lost:-0} != 0 ]]; then
    status=1
    cat "$dir/stderr" >&2
    cat "$log" >&2
  fi
}

for n in 1 2 3; do
  run_one "case$n" "$hydlua" "$root/scripts/case$n.lua" --no-plot
done
run_one failures "$hydlua" "$work/failures.lua"
if [[ -x $build/tests/test_robust ]]; then
  run_one test_robust "$build/tests/test_robust"
fi
# every allocation of a run failed in turn: each path frees what it made
if [[ -x $build/tests/test_oom ]]; then
  run_one test_oom "$build/tests/test_oom"
fi
exit $status
