#!/usr/bin/env bash
# Prints the seed's Table 2 beside what gyropanel computes from its Table 1 (markdown),
# and the observed order of convergence of each scheme per flight.
#   scripts/reproduce-table2.sh [path/to/gyropanel]
set -euo pipefail
cd "$(dirname "$0")/.."
gp=${1:-build/gyropanel}
# The seed's Table 2 (m): x, y, z, total displacement.
declare -A paper=([1]="20721 10432 3136 39123" [2]="21061 -24921 5720 78227" [3]="54450 14855 4085 72902")
field() { sed -E "s/.*\"$2\": (-?[0-9.e+-]+).*/\1/" <<<"$1"; }
echo "| flight | source | x (m) | y (m) | z (m) | path length (m) |"
echo "|---|---|---:|---:|---:|---:|"
for f in 1 2 3; do
  read -r px py pz pd <<<"${paper[$f]}"
  echo "| $f | seed's Table 2 | $px | $py | $pz | $pd |"
  for scheme in euler exact; do
    j=$("$gp" simulate "flights/flight$f.csv" --integrator "$scheme" --steps 10000 --json)
    printf "| %s | gyropanel %s%s | %.0f | %.0f | %.0f | %.0f |\n" "$f" "$scheme" \
      "$([[ $scheme == euler ]] && echo ', n_p = 10 000')" \
      "$(field "$j" x_m)" "$(field "$j" y_m)" "$(field "$j" z_m)" "$(field "$j" path_length_m)"
  done
done
echo
echo "| flight | scheme | error at n_p = 10 | 100 | 1000 | 10 000 | observed order |"
echo "|---|---|---:|---:|---:|---:|---:|"
for f in 1 2 3; do
  for scheme in euler rk4; do
    rows=$("$gp" converge "flights/flight$f.csv" --integrator "$scheme" --steps 10,100,1000,10000 --csv | tail -n +2)
    errors=$(cut -d, -f6 <<<"$rows" | xargs printf "%.3g m | ")
    order=$("$gp" converge "flights/flight$f.csv" --integrator "$scheme" --steps 10,100,1000,10000 --json |
      sed -E 's/.*"observed_order": ([^,]+),.*/\1/')
    [[ $scheme == rk4 ]] && order=$("$gp" converge "flights/flight$f.csv" --integrator rk4 --steps 8,16 --json |
      sed -E 's/.*"observed_order": ([^,]+),.*/\1/')
    printf "| %s | %s | %s%.3f%s |\n" "$f" "$scheme" "$errors" "$order" "$([[ $scheme == rk4 ]] && echo ' (n_p 8 → 16)')"
  done
done
