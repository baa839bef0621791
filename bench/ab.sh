#!/usr/bin/env bash
# bench/ab.sh: two builds side by side on bench/cases.lua, interleaved (A, B, A,
# B, ... for R rounds) so both see the same machine load; prints, per case,
# method and output, the median over rounds of each round's median time, for A,
# B and A/B (> 1: B is faster). Measures, never asserts.
#   bench/ab.sh BUILD_A BUILD_B [rounds=5] [reps=10] [batches=3] [methods=bdf]
# e.g. a build of the commit before against this one:
#   git worktree add /tmp/base HEAD~1 && cmake -S /tmp/base -B /tmp/base/build && cmake --build /tmp/base/build
#   bench/ab.sh /tmp/base/build build
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
a=${1:?build A}; b=${2:?build B}
rounds=${3:-5}; reps=${4:-10}; batches=${5:-3}; methods=${6:-bdf}
for d in "$a" "$b"; do
  [[ -x $d/hydlua ]] || { echo "bench/ab.sh: no hydlua in $d" >&2; exit 1; }
done
out=$(mktemp)
trap 'rm -f "$out"' EXIT
for ((r = 0; r < rounds; r++)); do
  for side in A B; do
    d=$a; [[ $side == B ]] && d=$b
    "$d/hydlua" "$root/bench/cases.lua" "$reps" "$batches" "$methods" |
      awk -v s="$side" 'NR > 1 { if ($4 == "1") print s, $1, $2, "1ms", $6; else print s, $1, $2, $4, $5 }' >> "$out"
  done
done
# lines: side case method output median
awk '
  function median(list,   n, v, i, j, t) {
    n = split(list, v, " ")
    for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (v[j] + 0 < v[i] + 0) { t = v[i]; v[i] = v[j]; v[j] = t }
    return n % 2 ? v[(n + 1) / 2] : (v[n / 2] + v[n / 2 + 1]) / 2
  }
  { key = $2 " " $3 " " $4; if (!(key in seen)) { seen[key] = 1; order[++k] = key }
    t[$1, key] = t[$1, key] " " $5 }
  END {
    printf "%-22s %10s %10s %7s\n", "case method output", "A ms", "B ms", "A/B"
    for (i = 1; i <= k; i++) {
      ma = median(t["A", order[i]]); mb = median(t["B", order[i]])
      printf "%-22s %10.3f %10.3f %7.2f\n", order[i], ma, mb, ma / mb
    }
  }' "$out"
echo "($rounds rounds of $reps x $batches runs per build, interleaved; A = $a, B = $b)"
