#!/usr/bin/env bash
# The random-world floor (docs/worlds.md, "The floor in CI"): generates the seeded batch of 200 worlds
# (`triflock worlds --count 200 --seed 1 --uavs 3,5,15,100`), sweeps it on every core and fails when
# fewer runs succeed than the recorded floor, or when any UAV touches an obstacle; swept again with
# position beacons (comms.beacon_hz 10), where no UAV may touch another either. Raise the floors
# when a change flies more of these worlds (the batch and the runs are deterministic, so the count
# is exact); never lower it without saying why in the commit.
#   tools/sweep-floor.sh [TRIFLOCK_BINARY]     (default build/triflock)
set -euo pipefail
cd "$(dirname "$0")/.."
floor=165          # of 200: the default controller of this commit (EPBHA with planning memory and map; memoryless: 133; 166 before the vertical probe, docs/algorithm.md §12, which loses two of these flights to UAV–UAV contacts in the blind spots (the beacons close them) and one to time, wins two, and wins 14 of the 1,004 of docs/worlds.md; 162 before dissolved followers boosted to their held slots, docs/algorithm.md §5; 164 before the opening overhead, §12, which loses two of these flights and wins two of the 1,004 of docs/worlds.md; 163 before the wall ahead was presumed under a plate after the dissolve too, and 160 before it was at all, docs/algorithm.md §12, "Under a plate")
beacon_floor=182   # of 200 with --set comms.beacon_hz=10 (176 before dissolved followers boosted to their held slots; 175 before the wall ahead was presumed under a plate after the dissolve too, and 171 before it was at all, docs/algorithm.md §12), which must also keep every UAV from touching another
bin=${1:-build/triflock}
work=$(mktemp -d /tmp/triflock-floor.XXXXXX)
trap 'rm -rf "$work"' EXIT
"$bin" worlds --count 200 --seed 1 --uavs 3,5,15,100 -o "$work/worlds" >/dev/null
status=0
# sweep NAME FLOOR MAX_UAV_CONTACTS [--set ...]
sweep() {
  local name=$1 want=$2 max_uav=$3 rc=0
  shift 3
  "$bin" sweep "$work/worlds" -j "$(nproc)" --keep none "$@" -o "$work/$name" >/dev/null 2>&1 || rc=$?
  [ "$rc" -le 1 ] || { echo "sweep-floor: triflock sweep ($name) exited $rc" >&2; status=1; return; }
  local summary=$work/$name/summary.json
  first() { grep -m1 "\"$1\"" "$summary" | tr -dc '0-9.'; }
  local succeeded obstacle uav
  succeeded=$(first succeeded)
  obstacle=$(first uav_obstacle)
  uav=$(first uav_uav)
  echo "sweep-floor ($name): $succeeded of 200 worlds succeeded (floor $want); contacts: $obstacle with obstacles, $uav between UAVs"
  [ "$succeeded" -ge "$want" ] || { echo "sweep-floor ($name): below the floor" >&2; status=1; }
  [ "$obstacle" -eq 0 ] || { echo "sweep-floor ($name): a UAV touched an obstacle" >&2; status=1; }
  [ "$max_uav" = any ] || [ "$uav" -le "$max_uav" ] || { echo "sweep-floor ($name): UAVs touched" >&2; status=1; }
}
sweep default "$floor" any
sweep beacons "$beacon_floor" 0 --set comms.beacon_hz=10
exit $status
