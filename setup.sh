#!/usr/bin/env bash
# setup.sh: installs the Debian 12 packages hydlua needs (only the missing ones)
# and builds into ./build (Release). Quiet on success; on failure prints what
# failed and the build log. Safe to run again.
set -euo pipefail
cd "$(dirname "$0")"

# liblapack3/libblas3: the reference LAPACK and BLAS, loaded on first use (src/sim/lapack.c)
# lua-check: luacheck, run by ctest over the Lua sources (tests/luacheck.sh);
# luarocks: .ci/run's `luarocks make` of hydlua-scm-1.rockspec (tests/luarocks.sh)
# libcminpack-dev, libnlopt-dev: hyd.fit's Levenberg-Marquardt, hyd.optimize's NLopt
#   (their headers; the libraries are loaded when first used, src/sim/dynlib.c)
# libxml2-dev, unzip: the FMU test harness (tests/fmu/test_fmu.c) reads an exported FMU
# g++, libdragonbox-dev: the number formatter's shortest digits (src/model/numtext_digits.cc)
# libsuitesparse-dev: KLU, behind SUNDIALS' sunlinsol_klu (solver.linear_solver = "sparse", src/sim/linsol.c)
PKGS=(liblua5.4-dev lua5.4 libsundials-dev liblapack3 libblas3 lua-busted gnuplot-nox
      cmake gcc libc6-dev make pkg-config lua-check luarocks
      libcminpack-dev libnlopt-dev libxml2-dev unzip g++ libdragonbox-dev
      libsuitesparse-dev)

die() { echo "setup.sh: $*" >&2; exit 1; }

missing=()
for p in "${PKGS[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ $status == "install ok installed" ]] || missing+=("$p")
done

if ((${#missing[@]})); then
  command -v apt-get >/dev/null || die "missing ${missing[*]} and no apt-get (Debian 12 expected)"
  sudo=()
  if [[ $(id -u) -ne 0 ]]; then
    command -v sudo >/dev/null || die "missing ${missing[*]}; run as root or install sudo"
    sudo=(sudo)
  fi
  echo "setup.sh: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get update -qq >/dev/null || die "apt-get update failed"
  "${sudo[@]}" apt-get install -y -qq "${missing[@]}" >/dev/null </dev/null \
    || die "apt-get install ${missing[*]} failed"
fi

log=$(mktemp)
trap 'rm -f "$log"' EXIT
run() {
  if ! "$@" >>"$log" 2>&1; then
    cat "$log" >&2
    die "failed: $*"
  fi
}
run cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
run cmake --build build -j2
# A clean build is silent; compiler warnings are shown, not hidden.
if grep -q 'warning:' "$log"; then
  grep -A3 'warning:' "$log" >&2
fi
cp "$log" build/setup.log
