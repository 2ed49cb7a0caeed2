#!/usr/bin/env bash
# Runs the same commands through two gyropanel programs and compares what they print and
# draw, byte for byte: a refactoring that should change nothing is checked with it.
#   scripts/compare-builds.sh OLD_GYROPANEL NEW_GYROPANEL
# Exit 0 when everything is identical; otherwise the differing cases are listed, exit 1.
set -uo pipefail
cd "$(dirname "$0")/.."
old=$(realpath "$1") new=$(realpath "$2")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cases=(
  "--version"
  "--help"
  "simulate flights/flight1.csv"
  "simulate flights/flight2.csv --integrator exact --json"
  "simulate flights/flight3.csv --integrator rk4 --steps 1000"
  "converge flights/flight1.csv --steps 1..300 --csv"
  "converge flights/flight2.csv --steps 10:100000:9"
  "trace flights/flight1.csv --every 10"
  "trace flights/standard-rate-360.csv --every 5"
  "check flights/flight1.csv flights/flight2.csv flights/flight3.csv flights/climb-3000m.csv"
  "check tests/data/tables/bad-many-problems.csv"
  "check tests/data/tables/bad-unknown-columns.csv"
  "check tests/data/tables/bad-numbers.csv"
  "check flights/flight1.csv --aircraft tests/data/aircraft/many-problems.toml"
  "simulte flights/flight1.csv"
  "simulate --help"
  "converge --help"
  "trace --help"
  "check --help"
  "render --help"
  "flights/flight1.csv --help"
  "converge flights/flight1.csv --csv --json"
  "converge flights/flight1.csv --threads 999"
  "trace flights/flight1.csv --every -1"
  "render flights/flight1.csv --units metric --at 1 --out OUT"
  "simulate flights/flight1.csv --integrator verlet"
  "simulate flights/flight1.csv --steps 0"
  "trace flights/standard-rate-360.csv --every 5 --instruments real"
  "trace flights/flight1.csv --every 7.3 --instruments real --origin -35,150,300 --fail vacuum@600 --fail electrical@900"
  "trace flights/flight2.csv --every 3 --instruments real --fail static@120 --fail pitot@300 --qnh 990 --isa-dev 15 --kollsman 1000"
  "trace flights/climb-3000m.csv --every 2.5 --instruments real --variation 8 --dip -60"
  "trace flights/flight3.csv --every 11 --instruments ideal"
  "simulate flights/flight1.csv --instruments real"
  "simulate flights/flight2.csv --instruments real --json --fail vacuum@100 --origin 60,10,0"
  "simulate flights/flight3.csv --instruments real --integrator rk4 --isa-dev -20"
  "export flights/flight1.csv --format csv --every 5 --instruments real --out OUT"
  "export flights/flight2.csv --format acmi --every 2 --instruments real --fail electrical@60 --out OUT"
  "trace flights/flight1.csv --every 10 --instruments ideal"
  "trace flights/flight2.csv --every 7 --instruments real --fail vacuum@200 --fail electrical@400"
  "trace flights/climb-3000m.csv --every 3 --kollsman 1000 --fail static@100"
  "trace flights/flight1.csv --every 0.1 --steps 10"
  "trace flights/flight2.csv --integrator exact --every 30 --instruments real"
  "import --help"
  "check tests/data/tables/bad-settings.csv"
  "check flights/flight1.csv --aircraft tests/data/aircraft/missing-keys.toml"
  "check flights/flight1.csv --aircraft tests/data/aircraft/overfull-tank.toml"
  "check flights/flight1.csv --aircraft tests/data/aircraft/syntax-error.toml"
  "check flights/flight1.csv --aircraft tests/data/aircraft/too-many-tanks.toml"
  "simulate flights/flight2.csv --aircraft assets/aircraft/fast-trainer.toml --json"
  "trace flights/flight1.csv --every 60 --instruments real"
  "trace flights/flight2.csv --every 30 --instruments real --origin 47.26,11.34,581 --qnh 1002 --fail vacuum@300"
  "simulate flights/flight1.csv --qnh 5000"
  "converge flights/flight2.csv --steps 10:100000:9 --json"
  "export flights/flight1.csv --format csv --every 60 --out OUT"
  "export flights/flight2.csv --format gpx --every 30 --start 2026-05-01T09:30:00Z --out OUT"
  "import tests/data/tracks/gpx_Cessna_T182T_G1000_KPVU_takeoff_2014-03-29.gpx --out OUT"
  "flights/flight1.csv"
  "flights/no-such-flight.csv"
)
renders=(
  "render flights/flight1.csv --at 6:00 --out OUT"
  "render flights/flight1.csv --at 30:00 --units si --out OUT"
  "render flights/flight2.csv --at 9:40 --size 800x500 --out OUT"
  "render flights/flight1.csv --at 3:00 --instrument compass --size 300x300 --out OUT"
  "render flights/flight1.csv --at 3:00 --instrument attitude --size 300x300 --out OUT"
  "render flights/flight1.csv --view path --at 10:00 --out OUT"
  "render flights/flight2.csv --view speed --out OUT"
  "render flights/flight3.csv --view displacement --at 5:00 --out OUT"
  "render flights/flight1.csv --view convergence --steps-list 1:3000:40 --out OUT"
  "render flights/standard-rate-360.csv --at 1:30 --instruments real --out OUT"
  "render flights/flight1.csv --at 12:34 --instruments real --fail vacuum@300 --origin -40,170,0 --out OUT"
  "render flights/flight1.csv --at 1:02 --instrument turn-slip --instruments real --size 300x300 --out OUT"
  "render flights/flight2.csv --at 4:10 --instrument compass --instruments real --dip 70 --size 300x300 --out OUT"
  "render flights/flight1.csv --at 6:00 --instruments ideal --out OUT"
  "render flights/flight1.csv --at 30:00 --instruments ideal --units si --out OUT"
  "render flights/flight2.csv --at 9:40 --fail electrical@100 --fail vacuum@200 --out OUT"
  "render flights/climb-3000m.csv --at 5:00 --kollsman 1000 --fail pitot@60 --out OUT"
  "render flights/flight1.csv --at 3:00 --instrument turn-slip --fail electrical@10 --size 300x300 --out OUT"
  "render flights/flight1.csv --at 3:00 --instrument altimeter --instruments ideal --size 300x300 --out OUT"
  "render flights/flight1.csv --at 3:00 --instrument heading-indicator --size 300x300 --out OUT"
  "render flights/flight1.csv --at 3:00 --instrument airspeed --units si --size 300x300 --out OUT"
  "export flights/flight1.csv --format csv --every 5 --out OUT"
  "export flights/flight1.csv --format csv --every 5 --instruments ideal --out OUT"
  "export flights/flight2.csv --format csv --every 2.5 --origin 47.5,-122.3,130 --fail pitot@100 --out OUT"
  "export flights/flight1.csv --format acmi --every 3 --out OUT"
  "export flights/flight1.csv --format acmi --every 3 --instruments ideal --out OUT"
  "export flights/flight2.csv --format acmi --every 0.5 --origin -33.9,151.2,20 --start 2026-05-01T09:30:00Z --out OUT"
  "export flights/flight3.csv --format gpx --every 4 --out OUT"
  "export flights/flight3.csv --format kml --every 4 --out OUT"
  "export flights/flight1.csv --format igc --out OUT"
)
# Commands that write a file other than a PNG: EXT|COMMAND, the file compared too. TRACKS are
# flights the old program exported, BAD are broken tracks written below.
files=(
  "csv|import tests/data/tracks/igc_glider_Discus2c_C-GCFP_Florida_2019-02-17.igc --out OUT"
  "csv|import tests/data/tracks/gpx_Cessna_T182T_G1000_KPVU_takeoff_2014-03-29.gpx --out OUT"
  "csv|import tests/data/tracks/gpx_Cessna_T182T_G1000_KPVU_takeoff_2014-03-29.gpx --tolerance 10,5 --out OUT"
  "csv|import tests/data/tracks/igc_glider_Discus2c_C-GCFP_Florida_2019-02-17.igc --tolerance 60 --out OUT"
  "csv|import TRACKS/flight1.gpx --out OUT"
  "csv|import TRACKS/flight1.kml --out OUT"
  "csv|import TRACKS/flight1.igc --out OUT"
  "csv|import TRACKS/flight1.acmi --out OUT"
  "csv|import TRACKS/flight1.csv --out OUT"
  "csv|import TRACKS/flight2.gpx --out OUT"
  "csv|import TRACKS/flight3.kml --out OUT"
  "csv|import TRACKS/climb-3000m.igc --out OUT"
  "csv|import TRACKS/standard-rate-360.acmi --out OUT"
  "csv|import BAD/values.gpx --out OUT"
  "csv|import BAD/garbage.gpx --out OUT"
  "csv|import BAD/unpaired.kml --out OUT"
  "csv|import BAD/garbage.kml --out OUT"
  "csv|import BAD/records.igc --out OUT"
  "csv|import BAD/garbage.igc --out OUT"
  "csv|import BAD/not.acmi --out OUT"
  "csv|import BAD/numbers.acmi --out OUT"
  "csv|import BAD/columns.csv --out OUT"
  "csv|import BAD/cells.csv --out OUT"
  "csv|import BAD/quote.csv --out OUT"
  "csv|import BAD/garbage.csv --out OUT"
  "csv|import BAD/one-fix.gpx --out OUT"
  "csv|import BAD/empty.igc --out OUT"
  "csv|import BAD/missing.gpx --out OUT"
  "csv|import BAD/values.gpx --format csv --out OUT"
  "gpx|export flights/flight1.csv --format gpx --out OUT"
  "igc|export flights/flight2.csv --format igc --integrator exact --out OUT"
  "render flights/flight1.csv --at 12:00 --instruments real --kollsman 1020 --out OUT"
  "render flights/flight2.csv --at 4:00 --instruments ideal --out OUT"
  "render flights/flight3.csv --view convergence --integrator rk4 --steps-list 1:500:25 --out OUT"
)
failed=0 n=0 differing=0
compare() {  # name, then the command with OUT for an output file, then that file's extension
  local name=$1 cmd=$2 ext=${3:-png}
  for side in old new; do
    local exe=${!side} out="$work/$side-$name.$ext"
    (cd "$PWD" && eval "\"$exe\" ${cmd//OUT/$out}" >"$work/$side-$name.stdout" 2>"$work/$side-$name.stderr")
    echo $? >"$work/$side-$name.status"
    sed -i "s#$work/$side-#OUTDIR/#g; s#$exe#GYROPANEL#g" "$work/$side-$name.stdout" "$work/$side-$name.stderr"
  done
  n=$((n + 1))
  local before=$failed
  for part in stdout stderr status $ext; do
    [[ -e "$work/old-$name.$part" || -e "$work/new-$name.$part" ]] || continue
    if ! cmp -s "$work/old-$name.$part" "$work/new-$name.$part"; then
      echo "DIFFERENT ($part): gyropanel $cmd"
      failed=$((failed + 1))
    fi
  done
  ((failed == before)) || differing=$((differing + 1))
}
# The inputs of the file cases: flights exported by the old program, and broken tracks.
mkdir -p "$work/tracks" "$work/bad"
for flight in flight1 flight2 flight3 climb-3000m standard-rate-360; do
  for format in gpx kml igc acmi csv; do
    "$old" export "flights/$flight.csv" --format $format --out "$work/tracks/$flight.$format" >/dev/null 2>&1
  done
done
point='<ele>1</ele><time>2019-02-17T00:00:00Z</time></trkpt>'
printf '<gpx>\n<trk><trkseg><trkpt lat="97" lon="8">%s\n<trkpt lat="47" lon="x">%s\n<trkpt lat="47" lon="8"><ele>1</ele></trkpt>\n</trkseg></trk></gpx>\n' \
  "$point" "$point" >"$work/bad/values.gpx"
{ echo '<gpx><trk><trkseg>'; for k in $(seq 60); do echo "<trkpt lat=\"x$k\" lon=\"1\">$point"; done; echo '</trkseg></trk></gpx>'; } \
  >"$work/bad/garbage.gpx"
printf '<gpx><trk><trkseg>\n<trkpt lat="1" lon="2"><ele>3</ele><time>2019-02-17T00:00:00Z</time></trkpt></trkseg></trk></gpx>\n' \
  >"$work/bad/one-fix.gpx"
printf '<kml><Document><gx:Track>\n<when>2019-02-17T00:00:00Z</when>\n<when>2019-02-17T00:00:01Z</when>\n<gx:coord>8 47 500</gx:coord>\n</gx:Track></Document></kml>\n' \
  >"$work/bad/unpaired.kml"
{ echo '<kml><Placemark>'; for k in $(seq 60); do echo "<Point><coordinates>x$k,1,1</coordinates></Point>"; done; echo '</Placemark></kml>'; } \
  >"$work/bad/garbage.kml"
printf 'HFDTE170219\nB120000\nB12XX000000000N000000000EA0000000000\nB1200004700000N00800000EA0000000000\nB1200014760000N00800000EA0000000000\nB1200024700000N00800000EAxxxxx00000\n' \
  >"$work/bad/records.igc"
{ echo HFDTE170219; for k in $(seq 60); do echo "B12XX${k}000000000N000000000EA0000000000"; done; } >"$work/bad/garbage.igc"
: >"$work/bad/empty.igc"
printf 'hello\nFileType=text/acmi/tacview\n' >"$work/bad/not.acmi"
printf 'FileType=text/acmi/tacview\nFileVersion=3.0\n0,ReferenceTime=2019-02-17T00:00:00Z,ReferenceLongitude=y\n#x\n1,T=a|1|1\nnocomma\n' \
  >"$work/bad/numbers.acmi"
printf 'time,lat,lon\n0,1,2\n' >"$work/bad/columns.csv"
printf 'time,lat,lon,alt\n0,91,2,3\n1,1,2,x\nnot-a-time,1,2,3\n2,1,200,3\n3,1\n4,a,b,c\n' >"$work/bad/cells.csv"
printf 'time,lat,lon,alt\n0,1,2,3\n"4,1,2,3\n' >"$work/bad/quote.csv"
{ echo time,lat,lon,alt; for k in $(seq 60); do echo "$k,x,y,z"; done; } >"$work/bad/garbage.csv"
i=0
for c in "${cases[@]}"; do compare "case$i" "$c"; i=$((i + 1)); done
for c in "${renders[@]}"; do compare "render$i" "$c"; i=$((i + 1)); done
for c in "${files[@]}"; do
  cmd=${c#*|} cmd=${cmd//TRACKS/$work/tracks} cmd=${cmd//BAD/$work/bad}
  compare "file$i" "$cmd" "${c%%|*}"
  i=$((i + 1))
done
echo "$n commands compared: $((n - differing)) identical, $differing different"
((failed == 0))
