#!/usr/bin/env bash
# Installs the dependencies (if missing), then configures and builds gyropanel.
#   scripts/build.sh [BUILD_DIR] [--target TARGET] [extra cmake -D options...]
# Without --target it builds everything (program, module, tests, benchmarks); scripts/run.sh
# builds only the program and its module (--target gyropanel).
# With Ninja, and through ccache (scripts/compiler-cache.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${1:-build}
shift || true
target_args=()
if [[ "${1:-}" == "--target" ]]; then
  target_args=(--target "$2")
  shift 2
fi
scripts/install-deps.sh
source scripts/compiler-cache.sh

# A build folder made by another generator cannot be switched: start it afresh.
if [[ " ${cmake_accel_args[*]} " == *" Ninja "* && -f "$build_dir/CMakeCache.txt" ]] &&
   ! grep -q '^CMAKE_GENERATOR:INTERNAL=Ninja$' "$build_dir/CMakeCache.txt"; then
  echo "build.sh: $build_dir was made by another generator; starting it again with Ninja" >&2
  rm -rf "$build_dir"
fi
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "${cmake_accel_args[@]}" "$@" >/dev/null
cmake --build "$build_dir" -j"$(nproc)" "${target_args[@]}"
