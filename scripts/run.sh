#!/usr/bin/env bash
# Sets up, builds and opens the cockpit replaying the bundled flight 1.
# Extra arguments go to gyropanel (e.g. a flight file).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh build
exec build/gyropanel "$@"
