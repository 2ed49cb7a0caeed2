#!/usr/bin/env bash
# Builds the Debian package in its own build folder and, when lintian is installed, runs lintian
# on it: no errors allowed (the findings left are explained in docs/packaging.md).
#   packaging/make-deb.sh [--require-lintian] [BUILD_DIR]
#     BUILD_DIR: default build-deb/; the package is BUILD_DIR/gyropanel_VERSION_ARCH.deb
#     --require-lintian: fail when lintian is missing (CI: scripts/install-deps.sh --ci installs it)
# The folder is configured as Debian wants the package: prefix /usr (so the module goes to the
# multiarch LIBDIR), expat and GeographicLib linked from their shared libraries, no tests or
# benchmarks.
set -euo pipefail
cd "$(dirname "$0")/.."
require_lintian=false
if [[ "${1:-}" == "--require-lintian" ]]; then
  require_lintian=true
  shift
fi
build=${1:-build-deb}
scripts/install-deps.sh
source scripts/compiler-cache.sh
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release "${cmake_accel_args[@]}" -DCMAKE_INSTALL_PREFIX=/usr \
  -DGYROPANEL_STATIC_ARCHIVES=OFF -DGYROPANEL_BUILD_TESTS=OFF -DGYROPANEL_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j"$(nproc)" >/dev/null
rm -f "$build"/gyropanel_*.deb
(cd "$build" && cpack -G DEB >cpack.log) || { cat "$build/cpack.log" >&2; exit 1; }
deb=$(ls "$build"/gyropanel_*.deb)
echo "make-deb: $deb, $(du -k "$deb" | cut -f1) KiB"
dpkg-deb --field "$deb" Package Version Architecture Section Depends Recommends
if ! command -v lintian >/dev/null; then
  if $require_lintian; then
    echo "make-deb: lintian is missing (scripts/install-deps.sh --ci installs it)" >&2
    exit 1
  fi
  echo "make-deb: lintian is not installed: the package is not checked (scripts/install-deps.sh --ci)"
  exit 0
fi
# root runs lintian only with --allow-root; it exits non-zero for errors.
lintian --allow-root --fail-on error "$deb" | tee "$build/lintian.txt"
if grep -q '^E: ' "$build/lintian.txt"; then
  echo "make-deb: lintian reports errors" >&2
  exit 1
fi
echo "make-deb: lintian reports no errors ($(grep -c '^W: ' "$build/lintian.txt" || true) warnings)"
