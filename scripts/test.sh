#!/usr/bin/env bash
# The README's test command: installs what is missing, configures, builds, runs the default test tiers
# (unit, verification, cross_model, regression, install — never bench).
#   scripts/test.sh               Release build in build/, all default tiers
#   scripts/test.sh --sanitize    additionally an ASan+UBSan build in build-asan/, unit + verification tiers
# In CI (CI=true) warnings are errors and the sanitizer pass runs too.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
sanitize=0
[[ "${CI:-}" == "true" ]] && { export GW_WERROR=ON; sanitize=1; }
for a in "$@"; do
  case "$a" in
    --sanitize) sanitize=1 ;;
    --no-sanitize) sanitize=0 ;;
    *) echo "test.sh: unknown option '$a' (allowed: --sanitize, --no-sanitize)" >&2; exit 2 ;;
  esac
done
jobs=$(nproc)

"$here/scripts/setup.sh" "$here/build"
(cd "$here/build" && ctest --output-on-failure -j "$jobs" -LE bench)

if ((sanitize)); then
  GW_BUILD_TYPE=RelWithDebInfo GW_SANITIZE=ON "$here/scripts/setup.sh" "$here/build-asan"
  (cd "$here/build-asan" && ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1 \
     ctest --output-on-failure -j "$jobs" -L 'unit|verification')
fi
