#!/usr/bin/env bash
# tests/layers.sh OBJECT...: checks the call graph of the core's object files
# (each src/<layer>/<file>.c.o) from their symbols: an object depends on the one
# that defines a symbol it uses. Fails when a lower layer uses a higher one
# (model -> sim -> fmu -> lua, DESIGN.md) or when the objects of one layer call each
# other in a cycle (e.g. simulate.c <-> rk4.c, issue 11). Run by ctest.
set -euo pipefail
objs=()
for a in "$@"; do IFS=';' read -r -a part <<<"$a"; objs+=("${part[@]}"); done
((${#objs[@]})) || { echo "layers.sh: no object files given" >&2; exit 2; }
syms=$(for o in "${objs[@]}"; do
  [[ $o =~ /src/([a-z]+/[A-Za-z0-9_]+)\.c\.o$ ]] || continue
  name=${BASH_REMATCH[1]}
  nm --defined-only -g "$o" | awk -v n="$name" 'NF == 3 { print n, "D", $3 }'
  nm -u "$o" | awk -v n="$name" '{ print n, "U", $2 }'
done)
# "from to" for each call between two objects; upward calls are reported
edges=$(awk '
  function rank(l) { return l == "model" ? 0 : l == "sim" ? 1 : l == "fmu" ? 2 : l == "lua" ? 3 : 9 }
  $2 == "D" { def[$3] = $1; next }
  { use[NR] = $1 " " $3 }
  END {
    for (i in use) {
      split(use[i], u, " "); to = def[u[2]]
      if (to == "" || to == u[1]) continue
      split(u[1], a, "/"); split(to, b, "/")
      if (rank(b[1]) > rank(a[1])) printf "UP %s calls up into %s (%s)\n", u[1], to, u[2]
      else if (a[1] == b[1]) print u[1], to
    }
  }' <<<"$syms" | sort -u)
if grep -q '^UP ' <<<"$edges"; then
  grep '^UP ' <<<"$edges" | sed 's/^UP /layers.sh: /' >&2
  exit 1
fi
if ! tsort <<<"$edges" >/dev/null 2>/tmp/layers.$$; then
  echo "layers.sh: the objects of a layer call each other in a cycle:" >&2
  cat /tmp/layers.$$ >&2
  rm -f /tmp/layers.$$
  exit 1
fi
rm -f /tmp/layers.$$
echo "layers.sh: ${#objs[@]} objects, $(grep -c . <<<"$edges") calls between objects of a layer, no cycle, none upward"
