#!/usr/bin/env bash
# The random-world floor (docs/worlds.md, "The floor in CI"): generates the seeded batch of 200 worlds
# (`triflock worlds --count 200 --seed 1 --uavs 3,5,15,100`), sweeps it on every core and fails when
# fewer runs succeed than the recorded floor, or when any UAV touches an obstacle. Raise the floor
# when a change flies more of these worlds (the batch and the runs are deterministic, so the count
# is exact); never lower it without saying why in the commit.
#   tools/sweep-floor.sh [TRIFLOCK_BINARY]     (default build/triflock)
set -euo pipefail
cd "$(dirname "$0")/.."
floor=147   # of 200: the controller of this commit (EPBHA with planning memory; memoryless: 135)
bin=${1:-build/triflock}
work=$(mktemp -d /tmp/triflock-floor.XXXXXX)
trap 'rm -rf "$work"' EXIT
"$bin" worlds --count 200 --seed 1 --uavs 3,5,15,100 -o "$work/worlds" >/dev/null
rc=0
"$bin" sweep "$work/worlds" -j "$(nproc)" --keep none -o "$work/sweep" >/dev/null 2>&1 || rc=$?
[ "$rc" -le 1 ] || { echo "sweep-floor: triflock sweep exited $rc" >&2; exit 1; }
summary=$work/sweep/summary.json
first() { grep -m1 "\"$1\"" "$summary" | tr -dc '0-9.'; }
succeeded=$(first succeeded)
obstacle=$(first uav_obstacle)
uav=$(first uav_uav)
echo "sweep-floor: $succeeded of 200 worlds succeeded (floor $floor); contacts: $obstacle with obstacles, $uav between UAVs"
[ "$succeeded" -ge "$floor" ] || { echo "sweep-floor: below the floor" >&2; exit 1; }
[ "$obstacle" -eq 0 ] || { echo "sweep-floor: a UAV touched an obstacle" >&2; exit 1; }
