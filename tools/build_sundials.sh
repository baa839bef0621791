#!/usr/bin/env bash
# tools/build_sundials.sh: builds an optimised SUNDIALS 6.4 from Debian 12's own
# source package, for `cmake -DSUNDIALS_DIR=...` (README, "Speed and the SUNDIALS
# build"). Not run by CI or ctest; nothing lands in the repository.
#   tools/build_sundials.sh [PREFIX] [SOURCE]
#     PREFIX  install prefix (default /opt/sundials-6.4-O2)
#     SOURCE  an unpacked source tree, or a .dsc beside its tarballs; default:
#             `apt-get source sundials` (needs a deb-src line and dpkg-dev)
# Why: Debian's libsundials 6.4.1 is built without optimisation. Its
# debian/rules passes -DCMAKE_C_FLAGS=-fcommon, which replaces the -O2 of
# dpkg-buildflags' CFLAGS (CMake takes $CFLAGS only when CMAKE_C_FLAGS is not
# given), under build type None. This build is upstream's Release (-O3 -DNDEBUG)
# of the same source with Debian's patches, the packages hydlua links (CVODES,
# CVODE, serial N_Vector, dense/band/sparse matrices and solvers, KLU), shared
# and static libraries, the static ones position-independent as Debian's (the
# FMU and sunlinsol_klu are linked from them into shared objects).
set -euo pipefail
prefix=${1:-/opt/sundials-6.4-O2}
src=${2:-}
jobs=${JOBS:-2}
die() { echo "tools/build_sundials.sh: $*" >&2; exit 1; }
command -v cmake >/dev/null || die "cmake not found (apt-get install cmake)"

work=$(mktemp -d "${TMPDIR:-/tmp}/sundials-build.XXXXXX")
trap 'rm -rf "$work"' EXIT
if [[ -z $src ]]; then
  command -v dpkg-source >/dev/null || die "dpkg-source not found (apt-get install dpkg-dev)"
  (cd "$work" && apt-get source -qq sundials >/dev/null) \
    || die "apt-get source sundials failed (is a deb-src line configured? apt-get update after adding it)"
  src=$(find "$work" -mindepth 1 -maxdepth 1 -type d -name 'sundials-*' | head -n1)
elif [[ $src == *.dsc ]]; then
  [[ -f $src ]] || die "no such file: $src"
  dpkg-source -x "$src" "$work/src" >/dev/null || die "dpkg-source -x $src failed"
  src=$work/src
fi
[[ -f $src/CMakeLists.txt && -d $src/src/cvodes ]] || die "not a SUNDIALS source tree: $src"
grep -q 'VERSION "6\.' "$src/CMakeLists.txt" || echo "tools/build_sundials.sh: warning: not SUNDIALS 6.x? hydlua needs 6" >&2

# KLU as Debian builds it: hydlua links sunlinsol_klu (solver.linear_solver = "sparse")
multiarch=$(gcc -print-multiarch 2>/dev/null || true)
libdir=/usr/lib${multiarch:+/$multiarch}
[[ -f /usr/include/suitesparse/klu.h && -e $libdir/libklu.so ]] \
  || die "KLU not found (apt-get install libsuitesparse-dev; setup.sh installs it)"
cmake -S "$src" -B "$work/build" \
  -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_INSTALL_PREFIX="$prefix" \
  -DCMAKE_INSTALL_LIBDIR=lib \
  -DBUILD_SHARED_LIBS=ON -DBUILD_STATIC_LIBS=ON \
  -DCMAKE_POSITION_INDEPENDENT_CODE=ON \
  -DBUILD_CVODE=ON -DBUILD_CVODES=ON \
  -DBUILD_ARKODE=OFF -DBUILD_IDA=OFF -DBUILD_IDAS=OFF -DBUILD_KINSOL=OFF \
  -DBUILD_FORTRAN_MODULE_INTERFACE=OFF -DENABLE_MPI=OFF -DENABLE_OPENMP=OFF \
  -DENABLE_PTHREAD=OFF -DENABLE_LAPACK=OFF \
  -DENABLE_KLU=ON -DKLU_INCLUDE_DIR=/usr/include/suitesparse -DKLU_LIBRARY_DIR="$libdir" \
  -DEXAMPLES_ENABLE_C=OFF -DEXAMPLES_ENABLE_CXX=OFF -DEXAMPLES_INSTALL=OFF \
  >"$work/configure.log" 2>&1 || { cat "$work/configure.log" >&2; die "configure failed"; }
cmake --build "$work/build" -j"$jobs" >"$work/build.log" 2>&1 \
  || { tail -n 40 "$work/build.log" >&2; die "build failed"; }
cmake --install "$work/build" >"$work/install.log" 2>&1 \
  || { cat "$work/install.log" >&2; die "install into $prefix failed (writable?)"; }
cat <<EOF
SUNDIALS installed in $prefix (Release). Build hydlua against it:
  cmake -S . -B build-opt -DCMAKE_BUILD_TYPE=Release -DSUNDIALS_DIR=$prefix/lib/cmake/sundials
  cmake --build build-opt -j2 && ctest --test-dir build-opt --output-on-failure
EOF
