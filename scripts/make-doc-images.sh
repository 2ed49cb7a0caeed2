#!/usr/bin/env bash
# Remakes docs/images/*.png with `gyropanel render` (headless: no display, no GPU).
# Usage: scripts/make-doc-images.sh [path/to/gyropanel]   (default: build/gyropanel)
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
exe="${1:-$root/build/gyropanel}"
if [[ ! -x "$exe" ]]; then
  echo "make-doc-images: $exe is not an executable; build first (cmake --build build) or pass its path" >&2
  exit 2
fi
out="$root/docs/images"
mkdir -p "$out"
flights="$root/flights"

render() { "$exe" render "$@" >/dev/null; }

# The seed's Figure 10: flight 1 at the start, and in two later conditions.
render "$flights/flight1.csv" --at 0      --out "$out/panel-flight1-start.png"
render "$flights/flight1.csv" --at 6:00   --out "$out/panel-flight1-06m00.png"
render "$flights/flight1.csv" --at 30:00  --out "$out/panel-flight1-30m00.png"
render "$flights/flight2.csv" --at 9:40   --out "$out/panel-flight2-09m40.png"
render "$flights/flight1.csv" --at 30:00  --units si --out "$out/panel-flight1-30m00-si.png"
render "$flights/standard-rate-360.csv" --at 5:45 --out "$out/panel-standard-rate-turn.png"
# The real instruments (the default) and the seed's ideal ones at the same moment.
render "$flights/flight1.csv" --at 10:00 --out "$out/panel-real.png"
render "$flights/flight1.csv" --at 10:00 --instruments ideal --out "$out/panel-ideal.png"

# One instrument each, from the teaching flights where they show something.
size=320x320
render "$flights/standard-rate-360.csv" --at 5:45 --instrument turn-slip --size $size --out "$out/turn-slip.png"
render "$flights/standard-rate-360.csv" --at 5:45 --instrument attitude  --size $size --out "$out/attitude.png"
render "$flights/flight1.csv"  --at 6:00  --instrument compass   --size $size --out "$out/compass.png"
render "$flights/standard-rate-360.csv" --at 5:15 --instrument compass --size $size --out "$out/compass-wet-turn.png"
render "$flights/standard-rate-360.csv" --at 5:15 --instrument compass --size $size --compass-face seed \
  --out "$out/compass-seed.png"
render "$flights/flight1.csv"  --at 6:00  --instrument heading-indicator --size $size --out "$out/heading-indicator.png"
render "$flights/flight1.csv"  --at 30:00 --instrument altimeter --size $size --out "$out/altimeter.png"
render "$flights/flight1.csv"  --at 30:00 --instrument airspeed  --size $size --out "$out/airspeed.png"
render "$flights/flight1.csv"  --at 5:00  --instrument vsi       --size $size --out "$out/vsi.png"
render "$flights/flight1.csv"  --at 30:00 --instrument rpm       --size $size --out "$out/rpm.png"
render "$flights/flight1.csv"  --at 30:00 --instrument mach      --size $size --out "$out/mach.png"
render "$flights/flight1.csv"  --at 30:00 --instrument fuel      --size 960x320 --out "$out/fuel.png"
render "$flights/climb-3000m.csv" --at 5:00 --instrument temperature --size 960x200 --out "$out/temperature.png"
render "$flights/climb-3000m.csv" --at 5:00 --instrument pressure    --size 960x200 --out "$out/pressure.png"

# Recorded tracks imported, drawn over their fitted tables (docs/interop.md).
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$root"/tests/data/tracks/gpx_Cessna_T182T_G1000_KPVU_takeoff_2014-03-29.gpx "$work/cessna.gpx"
cp "$root"/tests/data/tracks/igc_glider_Discus2c_C-GCFP_Florida_2019-02-17.igc "$work/glider.igc"
"$exe" import "$work/cessna.gpx" --out "$work/cessna.csv" >/dev/null
"$exe" import "$work/glider.igc" --out "$work/glider.csv" >/dev/null
render "$work/cessna.csv" --view path --size 1400x900 --out "$out/import-cessna-path.png" 2>/dev/null
render "$work/glider.csv" --view path --size 1400x900 --out "$out/import-glider-path.png" 2>/dev/null
# An airliner-like track: a table flown and exported a fix every 30 s (as ADS-B sites give
# them), imported back (docs/interop.md, "Fit figures").
cat > "$work/airliner-flown.csv" <<'TABLE'
#! origin_lat_deg = 47.26
#! origin_lon_deg = 11.35
#! field_elevation_m = 580
maneuver,v_hor_kmh,v_vert_kmh,heading_deg,duration_min,note
0,300,0,90,0,Take-off
1,800,30,90,25,Climb
2,850,0,90,3,Level off
3,850,0,150,2,Right turn
4,850,0,150,53.5,Cruise
5,700,-30,200,5,Descent and right turn
6,400,-30,200,11.5,Descent
TABLE
"$exe" export "$work/airliner-flown.csv" --format gpx --every 30 --out "$work/airliner.gpx" >/dev/null
"$exe" import "$work/airliner.gpx" --out "$work/airliner.csv" >/dev/null
render "$work/airliner.csv" --view path --size 1400x900 --out "$out/import-airliner-path.png" 2>/dev/null

# A crab in wind (docs/instruments.md): 90 kt TAS in a wind from 270 at 25 kt, heading 343.87
# (360 - asin(25/90)) holds the course 000; the aircraft's arrow is its heading, the path its track.
printf '%s\n' '#! wind = 270@25' 'v_hor_kmh,v_vert_kmh,heading_deg,duration_min' '166.68,0,343.87,0' \
  '166.68,0,343.87,6' >"$work/crab.csv"
render "$work/crab.csv" --view path --at 3:20 --size 1000x700 --out "$out/crab-in-wind.png"

echo "make-doc-images: wrote $(ls "$out"/*.png | wc -l) images to $out"
