#!/usr/bin/env bash
# Sets up, builds what the tests need (the gyropanel_tests target: the test programs, the program
# and its module, the manual page; not the benchmarks, which scripts/build.sh builds) and runs
# the whole test suite.
#   scripts/test.sh             the normal build (build/)
#   scripts/test.sh --sanitize  the same tests built with ASan + UBSan (build-asan/)
# With GYROPANEL_NO_SKIPS=1 (.ci/run sets it) a test that skips itself (exit 77: a tool it needs
# is missing) fails the run instead of passing quietly.
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ "${1:-}" == "--sanitize" ]]; then
  build_dir=build-asan
  scripts/build.sh "$build_dir" --target gyropanel_tests -DGYROPANEL_SANITIZE=ON -DGYROPANEL_BUILD_BENCH=OFF \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  export LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp:print_suppressions=0
else
  build_dir=build
  scripts/build.sh "$build_dir" --target gyropanel_tests
fi
log=$build_dir/ctest.log
ctest --test-dir "$build_dir" --output-on-failure -j"$(nproc)" | tee "$log"
if [[ ${GYROPANEL_NO_SKIPS:-} == 1 ]] && grep -q '(Skipped)$' "$log"; then
  echo "test.sh: tests skipped (a tool they need is missing; scripts/install-deps.sh installs it):" >&2
  grep '(Skipped)$' "$log" >&2
  exit 1
fi
