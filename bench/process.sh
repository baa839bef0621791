#!/usr/bin/env bash
# bench/process.sh: process start to exit: `lua5.4 -e ''` against `hydlua -e ''`
# (start-up alone), then `hydlua scripts/case2.lua` end to end, with and without
# the figure: median, min and max over N runs (default 20) in a scratch directory
# under $TMPDIR (the CSV is fsync'd: TMPDIR=/dev/shm leaves the disk out).
# With more builds after N, each line runs them in turn, run by run (a shared
# machine's load then weighs on all alike), each build with the case2.lua of the
# source tree it was configured from (its CMakeCache.txt). Measures, never asserts.
#   bench/process.sh [build] [N] [build2 ...]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
n=${2:-20}
builds=("$build" "${@:3}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
hydluas=() scripts=()
for b in "${builds[@]}"; do
  b=$(cd "$b" 2>/dev/null && pwd) || { echo "bench/process.sh: no build directory $b" >&2; exit 1; }
  [[ -x $b/hydlua ]] || { echo "bench/process.sh: no hydlua at $b/hydlua (build first)" >&2; exit 1; }
  src=$(sed -n 's/^CMAKE_HOME_DIRECTORY:INTERNAL=//p' "$b/CMakeCache.txt" 2>/dev/null || true)
  [[ -f $src/scripts/case2.lua ]] || src=$root
  hydluas+=("$b/hydlua")
  scripts+=("$src/scripts/case2.lua")
done
cd "$work"

# stats LABEL: median, min and max of the microsecond times on stdin.
stats() {
  sort -n | awk -v label="$1" -v n="$n" '
    { v[NR] = $1 }
    END { med = (n % 2) ? v[(n + 1) / 2] : (v[n / 2] + v[n / 2 + 1]) / 2
          printf "%-34s median %8.1f ms  min %8.1f ms  max %8.1f ms  (%d runs)\n",
                 label, med / 1000, v[1] / 1000, v[n] / 1000, n }'
}

# measure LABEL CMD...: CMD n times; "@" in CMD stands for each build's hydlua and
# "%" for its case2.lua, the builds in turn within each round. With LUA=1, a round
# starts with `lua5.4 -e ''`, measured as a build of its own.
measure() {
  local label=$1; shift
  local k i t0 t1 nb=${#hydluas[@]} first=0
  local -a times labels
  ((LUA)) && first=-1
  for ((i = 0; i < n; i++)); do
    for ((k = first; k < nb; k++)); do
      local cmd=("$@") j
      if ((k < 0)); then
        cmd=(lua5.4 -e '')
      else
        for j in "${!cmd[@]}"; do
          [[ ${cmd[j]} == @ ]] && cmd[j]=${hydluas[k]}
          [[ ${cmd[j]} == % ]] && cmd[j]=${scripts[k]}
        done
      fi
      t0=${EPOCHREALTIME/[.,]/}   # microseconds, without forking date(1)
      "${cmd[@]}" > /dev/null
      t1=${EPOCHREALTIME/[.,]/}
      times[(k + 1) * n + i]=$(( t1 - t0 ))
    done
  done
  for ((k = first; k < nb; k++)); do
    local tag=$label
    if ((k < 0)); then tag="lua5.4 -e ''"
    elif ((nb > 1)); then tag="$label [$((k + 1))]"
    fi
    printf '%s\n' "${times[@]:(k + 1) * n:n}" | stats "$tag"
  done
}

LUA=0
command -v lua5.4 >/dev/null && LUA=1
measure "hydlua -e ''" @ -e ''
LUA=0
measure "case2, no figure" @ % --no-plot
measure "case2, with figure" @ %
((${#builds[@]} > 1)) && for k in "${!hydluas[@]}"; do echo "[$((k + 1))] ${hydluas[k]}"; done
exit 0
