#!/usr/bin/env bash
# `mpirun -np 3 triflock sweep` against a local `-j 2` sweep of the same 60 runs (docs/cluster.md):
# sweep.csv the same but for wall_time_s, summary.json the same byte for byte, the same exit
# status; bad input exits 2 and an output that cannot be made exits 3 under mpirun as well.
# usage: tests/mpi/sweep_test.sh MPIRUN TRIFLOCK
set -euo pipefail
mpirun=$1
triflock=$2
dir=$(mktemp -d "${TMPDIR:-/tmp}/triflock-mpi-sweep.XXXXXX")
trap 'rm -rf "$dir"' EXIT
ranks() { timeout 240 "$mpirun" --oversubscribe --allow-run-as-root -np "$@"; }
fail() { echo "FAIL: $*" >&2; exit 1; }

"$triflock" worlds --count 20 --seed 5 --uavs 3,5 -o "$dir/worlds" >/dev/null

local_status=0
"$triflock" sweep "$dir/worlds" --seeds 1..3 -j 2 --keep none -o "$dir/local" || local_status=$?
mpi_status=0
ranks 3 "$triflock" sweep "$dir/worlds" --seeds 1..3 --keep none -o "$dir/mpi" || mpi_status=$?

[ "$(wc -l <"$dir/local/sweep.csv")" -eq 61 ] || fail "local sweep.csv has not 60 rows"
[ "$(wc -l <"$dir/mpi/sweep.csv")" -eq 61 ] || fail "MPI sweep.csv has not 60 rows"
# every column but the last, wall_time_s
diff <(cut -d, -f1-14 "$dir/local/sweep.csv") <(cut -d, -f1-14 "$dir/mpi/sweep.csv") ||
  fail "sweep.csv differs from the local sweep's"
cmp "$dir/local/summary.json" "$dir/mpi/summary.json" || fail "summary.json differs from the local sweep's"
[ "$local_status" = "$mpi_status" ] || fail "exit $mpi_status under mpirun, $local_status locally"
[ "$local_status" -le 1 ] || fail "the local sweep exited $local_status"
# the runs really flew: some reached the team goal
grep -q ',0,1,' "$dir/mpi/sweep.csv" || fail "no run succeeded"
[ ! -e "$dir/mpi/runs" ] || fail "--keep none left run folders"

# every run folder kept, each with what `triflock run` writes
ranks 2 "$triflock" sweep "$dir/worlds" --seeds 1 --keep all -o "$dir/all" || [ $? -eq 1 ] || fail "--keep all"
[ "$(ls "$dir/all/runs" | wc -l)" -eq 20 ] || fail "--keep all: not 20 run folders"
[ -f "$dir/all/runs/$(ls "$dir/all/runs" | head -1)/metrics.json" ] || fail "--keep all: no metrics.json"

# bad input: exit 2, nothing written
status=0
ranks 3 "$triflock" sweep "$dir/missing.yaml" -o "$dir/bad" 2>"$dir/bad.err" || status=$?
[ "$status" -eq 2 ] || fail "a missing scenario exited $status under mpirun, not 2"
grep -q "missing.yaml" "$dir/bad.err" || fail "the error does not name the scenario"
[ ! -e "$dir/bad/sweep.csv" ] || fail "bad input wrote sweep.csv"

# an output folder that cannot be made: exit 3 naming it
touch "$dir/file"
status=0
ranks 3 "$triflock" sweep "$dir/worlds" --seeds 1 -o "$dir/file/out" 2>"$dir/out.err" || status=$?
[ "$status" -eq 3 ] || fail "an output under a file exited $status under mpirun, not 3"
grep -q "$dir/file/out" "$dir/out.err" || fail "the error does not name the output"

# a rank killed while it flies (mpirun --enable-recovery keeps the job going): its run is one row
# with exit -2, every other row is the local sweep's, and the sweep ends
"$triflock" worlds --count 6 --seed 5 --uavs 100 -o "$dir/w100" >/dev/null
"$triflock" sweep "$dir/w100" -j 2 --keep none -o "$dir/w100-local" || true
TRIFLOCK_MPI_LOST_AFTER=5 timeout 240 "$mpirun" --enable-recovery --oversubscribe --allow-run-as-root \
  -x TRIFLOCK_MPI_LOST_AFTER -np 3 "$triflock" sweep "$dir/w100" --keep none -o "$dir/lost" >"$dir/lost.log" 2>&1 &
launched=$!
victim=
for _ in $(seq 600); do  # rank 2, once it has a flight (a child process) running
  for p in $(pgrep -f -- "sweep $dir/w100 --keep none -o $dir/lost" || true); do
    if tr '\0' '\n' <"/proc/$p/environ" 2>/dev/null | grep -qx OMPI_COMM_WORLD_RANK=2 && pgrep -P "$p" >/dev/null; then
      victim=$p
    fi
  done
  [ -n "$victim" ] && break
  sleep 0.05
done
[ -n "$victim" ] || fail "rank 2 never flew a run"
kill -9 "$victim"
wait "$launched" || true
grep -q "rank 2 stopped answering" "$dir/lost.log" || fail "rank 0 did not report the lost rank: $(cat "$dir/lost.log")"
[ "$(wc -l <"$dir/lost/sweep.csv")" -eq 7 ] || fail "the sweep with a lost rank has not 6 rows"
[ "$(cut -d, -f3 "$dir/lost/sweep.csv" | grep -cx -- -2)" -eq 1 ] || fail "not one run lost (exit -2)"
while IFS= read -r line; do
  case "$line" in
    *,*,-2,*) ;;
    *) grep -qxF -- "$line" <(cut -d, -f1-14 "$dir/w100-local/sweep.csv") || fail "row not the local one: $line" ;;
  esac
done < <(cut -d, -f1-14 "$dir/lost/sweep.csv")
python3 -c 'import json, sys; s = json.load(open(sys.argv[1])); sys.exit(s["failures"]["error"] != 1 or s["runs"] != 6)' \
  "$dir/lost/summary.json" || fail "summary.json does not count the lost run as an error"
echo "mpi sweep: 60 runs, the same rows as the local sweep; a killed rank lost one run"
