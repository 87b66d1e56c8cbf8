#!/usr/bin/env bash
# Builds the public XCS implementations that scripts/xcs-validation.sh --side-by-side compares
# against, from source trees the caller provides (nothing is vendored into this repository), with
# Debian's packages only (libcxxopts-dev for xcspp; libcjson-dev and libdsfmt-dev for XCSF, whose
# git submodules are not needed).
#   scripts/xcs-reference-build.sh xcspp SOURCE_DIR BUILD_DIR   -> BUILD_DIR/xcs
#   scripts/xcs-reference-build.sh xcsf  SOURCE_DIR BUILD_DIR   -> BUILD_DIR/xcsf (+ default.json)
# SOURCE_DIR is a checkout of m4saka/xcspp or xcsf-dev/xcsf; BUILD_DIR must lie outside the tree.
set -euo pipefail

if [ $# -ne 3 ]; then
  sed -n '2,8p' "$0" >&2
  exit 2
fi
source "$(dirname "$0")/lib.sh"
which="$1"
src="$(cd "$2" && pwd)"
out="$3"
mkdir -p "$out"
out="$(cd "$out" && pwd)"
jobs="${NAOXCS_JOBS:-2}"

case "$which" in
  xcspp) naoxcs_ensure_packages libcxxopts-dev ;;
  xcsf) naoxcs_ensure_packages libcjson-dev libdsfmt-dev ;;
esac

case "$which" in
  xcspp)
    # The library and its `xcs` tool, -O2 as its own CMake build; cxxopts comes from Debian
    # instead of the tool/cxxopts submodule. Its headers use std exceptions without including
    # <stdexcept>, which GCC 12 no longer pulls in: the compiler is told to include it first.
    [ -f "$src/include/xcspp/xcspp.hpp" ] || { echo "$src is not an xcspp checkout" >&2; exit 1; }
    mkdir -p "$out/obj"
    find "$src/src" "$src/tool/common" "$src/tool/xcs" -name '*.cpp' | sort | while read -r f; do
      o="$out/obj/$(echo "${f#"$src"/}" | tr / _).o"
      [ "$o" -nt "$f" ] && continue
      printf '%s\0%s\0' "$f" "$o"
    done | xargs -0 -r -n 2 -P "$jobs" sh -c \
      'g++ -std=c++17 -O2 -DNDEBUG -include stdexcept -I"'"$src"'/include" -I"'"$src"'/tool" -c "$0" -o "$1"'
    g++ -o "$out/xcs" "$out"/obj/*.o
    echo "built $out/xcs"
    ;;
  xcsf)
    # The stand-alone `main` of XCSF, single-threaded (no OpenMP, so CPU time compares with the
    # single-threaded naoxcs), -O3 as its own release build. Its sources include
    # "../lib/cJSON/cJSON.h" and "../lib/dSFMT/dSFMT.h"; two forwarding headers point those at
    # Debian's copies, and the library's dSFMT-19937 replaces the submodule's dSFMT.c.
    [ -f "$src/xcsf/xcsf.c" ] || { echo "$src is not an XCSF checkout" >&2; exit 1; }
    mkdir -p "$out/shim/inc" "$out/shim/lib/cJSON" "$out/shim/lib/dSFMT" "$out/obj"
    echo '#include <cjson/cJSON.h>' > "$out/shim/lib/cJSON/cJSON.h"
    echo '#include <dSFMT.h>' > "$out/shim/lib/dSFMT/dSFMT.h"
    sources=$(sed -n '/^set(XCSF_SOURCES/,/)/p' "$src/xcsf/CMakeLists.txt" | grep -o '[a-z_0-9]*\.c')
    for f in $sources main.c; do
      printf '%s\0%s\0' "$src/xcsf/$f" "$out/obj/${f%.c}.o"
    done | xargs -0 -r -n 2 -P "$jobs" sh -c \
      'gcc -std=gnu11 -O3 -DNDEBUG -DDSFMT_MEXP=19937 -I"'"$out"'/shim/inc" -c "$0" -o "$1"'
    gcc -o "$out/xcsf" "$out"/obj/*.o -ldSFMT-19937 -lcjson -lm
    cp "$src/cfg/default.json" "$out/default.json"
    echo "built $out/xcsf"
    ;;
  *)
    echo "xcs-reference-build.sh: unknown implementation $which (xcspp or xcsf)" >&2
    exit 2
    ;;
esac
