#!/usr/bin/env bash
# The headline figures of bench/results/README.md as medians of three runs:
# the configurations are interleaved (run 1 of each, then run 2, ...) so a
# slow spell of this shared machine does not fall on one configuration only.
#   bench/results/medians.sh          (BUILD=build; about 10 minutes)
# Writes bench/results/raw/medians-head.jsonl (one {"config","result"} line
# per run) and the peak memory of a million UAVs, then prints the medians.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${BUILD:-build}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target triflock >/dev/null
tf="$build/triflock"
raw=bench/results/raw
mkdir -p "$raw"
out="$raw/medians-head.jsonl"
: >"$out"
configs=(
  "n1e5-m1e4-early|--uavs 100000 --obstacles 10000 --steps 200 --threads 1"
  "n1e5-m1e4-crowded|--uavs 100000 --obstacles 10000 --warmup 1000 --steps 300 --threads 1"
  "n1e5-m1e4-crowded-t2|--uavs 100000 --obstacles 10000 --warmup 1000 --steps 300 --threads 2"
  "n1e4-m1e3-early|--uavs 10000 --obstacles 1000 --steps 200 --threads 1"
  "n1e6-m1e5-early|--uavs 1000000 --obstacles 100000 --steps 100 --threads 1"
  "n1e5-m1e3-size1.76-early|--uavs 100000 --obstacles 1000 --pillar-size 1.76 --steps 200 --threads 1"
  "n1e5-m1e5-size1.76-early|--uavs 100000 --obstacles 100000 --pillar-size 1.76 --steps 200 --threads 1"
)
for r in 1 2 3; do
  for c in "${configs[@]}"; do
    name=${c%%|*}
    args=${c#*|}
    [ "$name" = n1e6-m1e5-early ] && [ "$r" = 3 ] && continue  # two runs of the largest
    # shellcheck disable=SC2086
    echo "{\"config\":\"$name\",\"result\":$("$tf" bench $args | tail -1)}" >>"$out"
  done
done
/usr/bin/time -v "$tf" bench --uavs 1000000 --obstacles 10000 --steps 50 --threads 1 \
  >"$raw/n1e6-memory.jsonl" 2>"$raw/n1e6-memory.time.txt"
python3 - "$out" <<'PY'
import json, statistics as st, sys
runs = {}
for line in open(sys.argv[1]):
    j = json.loads(line)
    runs.setdefault(j["config"], []).append(j["result"])
for name, rs in runs.items():
    ns = [r["ns_per_uav_step"] for r in rs]
    m = st.median(ns)
    phases = {p: round(st.median(r["phase_ns_per_uav_step"][p] for r in rs), 1) for p in rs[0]["phase_ns_per_uav_step"]}
    print(f"{name:28s} median {m:6.1f} ns ({1e3 / m:5.2f}e6 UAV-steps/s), runs {[round(x) for x in ns]}, "
          f"peak {rs[0]['peak_rss_mib']:.0f} MiB, phases {phases}")
PY
grep -E 'Maximum resident' "$raw/n1e6-memory.time.txt"
