#!/usr/bin/env bash
# Sets up, builds and opens the cockpit replaying the bundled flight 1.
# Extra arguments go to gyropanel (e.g. a flight file). Builds only the program and its GUI
# module, not the tests and benchmarks (scripts/test.sh builds those).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh build --target gyropanel
exec build/gyropanel "$@"
