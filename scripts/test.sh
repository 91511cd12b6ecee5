#!/usr/bin/env bash
# The README's test command: installs what is missing, configures, builds, runs the default test tiers
# (unit, verification, cross_model, regression, install — never bench).
#   scripts/test.sh               Release build in build/, all default tiers
#   scripts/test.sh --sanitize    additionally an ASan+UBSan build in build-asan/, unit + verification tiers
#   scripts/test.sh --old-isa     the ASan+UBSan build's DEM kernels for x86-64-v2 (SSE4.2, no AVX): the SIMD
#                                 contact law (dem/lanes.h) at 2 lanes, whatever this host has, checked by the
#                                 sanitizers too (the Release build runs it at this host's width)
# In CI (CI=true) warnings are errors and the sanitizer pass runs too, on the old instruction set.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
sanitize=0
old_isa=0
[[ "${CI:-}" == "true" ]] && { export GW_WERROR=ON; sanitize=1; old_isa=1; }
for a in "$@"; do
  case "$a" in
    --sanitize) sanitize=1 ;;
    --no-sanitize) sanitize=0 ;;
    --old-isa) old_isa=1 ;;
    --no-old-isa) old_isa=0 ;;
    *) echo "test.sh: unknown option '$a' (allowed: --sanitize, --no-sanitize, --old-isa, --no-old-isa)" >&2; exit 2 ;;
  esac
done
jobs=$(nproc)

"$here/scripts/setup.sh" "$here/build"
(cd "$here/build" && ctest --output-on-failure -j "$jobs" -LE bench)

if ((old_isa)) && ((!sanitize)); then
  echo "test.sh: --old-isa applies to the sanitizer build: add --sanitize" >&2; exit 2
fi
if ((sanitize)); then
  march=()
  ((old_isa)) && march=(-DGW_MARCH=x86-64-v2)
  GW_BUILD_TYPE=RelWithDebInfo GW_SANITIZE=ON "$here/scripts/setup.sh" "$here/build-asan" "${march[@]}"
  (cd "$here/build-asan" && ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1 \
     ctest --output-on-failure -j "$jobs" -L 'unit|verification')
fi

