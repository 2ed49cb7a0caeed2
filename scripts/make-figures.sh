#!/usr/bin/env bash
# Remakes the seed's Figures 11-17 for its three flights with `gyropanel render --view`
# (headless) into docs/images/figures/, as shown in docs/reproduction.md.
#   scripts/make-figures.sh [path/to/gyropanel]   (default: build/gyropanel)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
exe="${1:-$root/build/gyropanel}"
out="$root/docs/images/figures"
mkdir -p "$out"
for f in 1 2 3; do
  for view in path speed displacement convergence; do
    "$exe" render "$root/flights/flight$f.csv" --view "$view" --size 1280x800 \
      --out "$out/flight$f-$view.png" >/dev/null
  done
done
echo "make-figures: wrote $(ls "$out" | wc -l) pictures to $out"
