#!/usr/bin/env bash
# bench/process.sh: process start to exit: `lua5.4 -e ''` against `hydlua -e ''`
# (start-up alone), then `hydlua scripts/case2.lua` end to end, with and without
# the figure: median, min and max over N runs (default 20) in a scratch directory
# under $TMPDIR (the CSV is fsync'd: TMPDIR=/dev/shm leaves the disk out).
# Measures, never asserts.   bench/process.sh [build] [N]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
n=${2:-20}
hydlua="$build/hydlua"
[[ -x $hydlua ]] || { echo "bench/process.sh: no hydlua at $hydlua (build first)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

measure() {
  local label=$1; shift
  local times=() i t0 t1
  for ((i = 0; i < n; i++)); do
    t0=${EPOCHREALTIME/[.,]/}   # microseconds, without forking date(1)
    "$@" > /dev/null
    t1=${EPOCHREALTIME/[.,]/}
    times+=($(( t1 - t0 )))
  done
  printf '%s\n' "${times[@]}" | sort -n | awk -v label="$label" -v n="$n" '
    { v[NR] = $1 }
    END { med = (n % 2) ? v[(n + 1) / 2] : (v[n / 2] + v[n / 2 + 1]) / 2
          printf "%-22s median %8.1f ms  min %8.1f ms  max %8.1f ms  (%d runs)\n",
                 label, med / 1000, v[1] / 1000, v[n] / 1000, n }'
}

if command -v lua5.4 >/dev/null; then measure "lua5.4 -e ''" lua5.4 -e ''; fi
measure "hydlua -e ''" "$hydlua" -e ''
measure "case2, no figure" "$hydlua" "$root/scripts/case2.lua" --no-plot
measure "case2, with figure" "$hydlua" "$root/scripts/case2.lua"
