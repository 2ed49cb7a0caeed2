#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite.
#   scripts/test.sh             the normal build (build/)
#   scripts/test.sh --sanitize  the same tests built with ASan + UBSan (build-asan/)
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ "${1:-}" == "--sanitize" ]]; then
  build_dir=build-asan
  scripts/build.sh "$build_dir" -DGYROPANEL_SANITIZE=ON -DGYROPANEL_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  export LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp:print_suppressions=0
else
  build_dir=build
  scripts/build.sh "$build_dir"
fi
ctest --test-dir "$build_dir" --output-on-failure -j"$(nproc)"
