#!/usr/bin/env bash
# Remakes the PNG icons (committed) from the SVG, at the usual hicolor sizes, with rsvg-convert
# (Debian package librsvg2-bin). Run after changing packaging/icons/*.svg.
set -euo pipefail
cd "$(dirname "$0")/icons"
id=io.github.gyropanel.Gyropanel
for size in 16 32 48 64 128 256; do
  mkdir -p "${size}x${size}"
  rsvg-convert -w "$size" -h "$size" "$id.svg" -o "${size}x${size}/$id.png"
done
