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
  "render flights/flight1.csv --at 12:00 --instruments real --kollsman 1020 --out OUT"
  "render flights/flight2.csv --at 4:00 --instruments ideal --out OUT"
  "render flights/flight3.csv --view convergence --integrator rk4 --steps-list 1:500:25 --out OUT"
)
failed=0 n=0 differing=0
compare() {  # name, then the command with OUT for an output file
  local name=$1 cmd=$2
  for side in old new; do
    local exe=${!side} out="$work/$side-$name.png"
    (cd "$PWD" && eval "\"$exe\" ${cmd//OUT/$out}" >"$work/$side-$name.stdout" 2>"$work/$side-$name.stderr")
    echo $? >"$work/$side-$name.status"
    sed -i "s#$work/$side-#OUTDIR/#g; s#$exe#GYROPANEL#g" "$work/$side-$name.stdout" "$work/$side-$name.stderr"
  done
  n=$((n + 1))
  local before=$failed
  for part in stdout stderr status png; do
    [[ -e "$work/old-$name.$part" || -e "$work/new-$name.$part" ]] || continue
    if ! cmp -s "$work/old-$name.$part" "$work/new-$name.$part"; then
      echo "DIFFERENT ($part): gyropanel $cmd"
      failed=$((failed + 1))
    fi
  done
  ((failed == before)) || differing=$((differing + 1))
}
i=0
for c in "${cases[@]}"; do compare "case$i" "$c"; i=$((i + 1)); done
for c in "${renders[@]}"; do compare "render$i" "$c"; i=$((i + 1)); done
echo "$n commands compared: $((n - differing)) identical, $differing different"
((failed == 0))
