#!/usr/bin/env bash
# Flatness of the cost per UAV-step, measured in interleaved rounds so that
# every configuration of a round sees the same state of this shared machine:
# N = 10^4, 10^5, 10^6 (M = N/10, the same forest around every UAV) and
# M = 10^3, 10^4, 10^5 at N = 10^4 with 1.76 m pillars: 10^3 of them at 5%
# cover the 10^4 UAVs' square, 10^4 and 10^5 an arena 10 and 100 times its
# area around it, so every UAV flies through the same forest and only the
# number of obstacles changes. One thread, the first 200 steps (100 for
# N = 10^6, 400 for the M sweep's 10^4 UAVs). Writes raw/flatness.jsonl and
# prints, per round, each configuration's ns per UAV-step and the round's
# max/min ratio.
#   BUILD=build bench/results/flatness.sh [ROUNDS]     (about 3 minutes a round)
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${BUILD:-build}
rounds=${1:-3}
tf="$build/triflock"
out=bench/results/raw/flatness.jsonl
: >"$out"
configs=(
  "N|n1e4|--uavs 10000 --obstacles 1000 --steps 200"
  "N|n1e5|--uavs 100000 --obstacles 10000 --steps 200"
  "N|n1e6|--uavs 1000000 --obstacles 100000 --steps 100"
  "M|m1e3|--uavs 10000 --obstacles 1000 --pillar-size 1.76 --steps 400"
  "M|m1e4|--uavs 10000 --obstacles 10000 --pillar-size 1.76 --steps 400"
  "M|m1e5|--uavs 10000 --obstacles 100000 --pillar-size 1.76 --steps 400"
)
for r in $(seq "$rounds"); do
  for c in "${configs[@]}"; do
    IFS='|' read -r sweep name args <<<"$c"
    # shellcheck disable=SC2086
    echo "{\"round\":$r,\"sweep\":\"$sweep\",\"config\":\"$name\",\"result\":$("$tf" bench $args --threads 1 | tail -1)}" >>"$out"
  done
done
python3 - "$out" <<'PY'
import json, statistics as st, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
for sweep in ("N", "M"):
    ratios = []
    for r in sorted({x["round"] for x in rows}):
        ns = {x["config"]: x["result"]["ns_per_uav_step"] for x in rows if x["round"] == r and x["sweep"] == sweep}
        ratio = max(ns.values()) / min(ns.values())
        ratios.append(ratio)
        print(f"sweep {sweep} round {r}: " + ", ".join(f"{k} {v:.1f} ns" for k, v in ns.items()) + f"; max/min {ratio:.2f}")
    print(f"sweep {sweep}: median max/min over the rounds {st.median(ratios):.2f}")
PY
