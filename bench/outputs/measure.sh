#!/usr/bin/env bash
# Output sizes and wall times of one flight with different `output` settings (docs/report-data.md,
# "Sizes and speed"): each setting flown ROUNDS times, interleaved, in the same session; prints one
# line per run and the median wall time and size of each setting.
#   bench/outputs/measure.sh [TRIFLOCK_BINARY] [SCENARIO] [ROUNDS] [THREADS]
# (defaults: build/triflock, bench/outputs/lattice-2000.yaml, 2 rounds, 1 thread)
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=${1:-build/triflock}
scenario=${2:-bench/outputs/lattice-2000.yaml}
rounds=${3:-2}
threads=${4:-1}
work=$(mktemp -d /tmp/triflock-outputs.XXXXXX)
trap 'rm -rf "$work"' EXIT
settings=("none|--set output.trajectory=none"
          "hdf5-every-10|--set output.every=10 --set output.trajectory=hdf5")
[ -n "${TRIFLOCK_MEASURE_CSV:-}" ] && settings+=("csv-every-10|--set output.every=10")
: >"$work/results"
for round in $(seq "$rounds"); do
  for s in "${settings[@]}"; do
    name=${s%%|*}
    args=${s#*|}
    out=$work/$name
    rm -rf "$out"
    start=$(date +%s.%N)
    rc=0
    # shellcheck disable=SC2086
    "$bin" run "$scenario" -o "$out" --quiet --threads "$threads" $args || rc=$?
    end=$(date +%s.%N)
    [ "$rc" -le 1 ] || { echo "measure: $name exited $rc" >&2; exit 1; }
    wall=$(echo "$end - $start" | bc)
    bytes=$(du -sb "$out" | cut -f1)
    files=$(cd "$out" && for f in *; do printf '%s=%s ' "$f" "$(stat -c %s "$f")"; done)
    printf '%s round %s: %.2f s wall, %s bytes: %s\n' "$name" "$round" "$wall" "$bytes" "$files"
    printf '%s %s %s\n' "$name" "$wall" "$bytes" >>"$work/results"
  done
done
for s in "${settings[@]}"; do
  name=${s%%|*}
  walls=$(awk -v n="$name" '$1 == n { print $2 }' "$work/results" | sort -n)
  median=$(awk '{ w[NR] = $1 } END { print (NR % 2) ? w[(NR + 1) / 2] : (w[NR / 2] + w[NR / 2 + 1]) / 2 }' <<<"$walls")
  bytes=$(awk -v n="$name" '$1 == n { b = $3 } END { print b }' "$work/results")
  printf '%s: median %.2f s wall over %s runs, %s bytes in all\n' "$name" "$median" "$(wc -l <<<"$walls")" "$bytes"
  echo "$name $median" >>"$work/medians"
done
awk '{ m[$1] = $2 } END { if (m["none"] > 0) printf "hdf5-every-10 / none: %.3f\n", m["hdf5-every-10"] / m["none"] }' \
  "$work/medians"
