#!/usr/bin/env bash
# Measures every figure of bench/results/README.md on this machine and keeps
# the raw outputs in bench/results/raw/ (one JSON line per bench run).
#   bench/results/run.sh            (BUILD=build-perf, REPS=2)
# Each bench configuration runs REPS times; the README gives the fastest run
# and the slowest (the machine may be shared). Takes about 20 minutes.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${BUILD:-build-perf}
reps=${REPS:-2}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" >/dev/null
tf="$build/triflock"
raw=bench/results/raw
mkdir -p "$raw"

{
  echo "date: $(date -u +%Y-%m-%dT%H:%MZ)"
  echo "commit: $(git rev-parse --short HEAD)"
  echo "compiler: $(${CXX:-c++} --version | head -1)"
  echo "nproc: $(nproc)"
  lscpu | grep -E 'Model name|^CPU\(s\)|Thread|Core|Socket|MHz|L1d|L2|L3'
  free -m | head -2
  uname -sr
} >"$raw/machine.txt"

bench() {  # bench NAME REPS ARGS...
  local name=$1 n=$2
  shift 2
  : >"$raw/$name.jsonl"
  for _ in $(seq "$n"); do "$tf" bench "$@" | tail -1 >>"$raw/$name.jsonl"; done
  echo "$name: $(wc -l <"$raw/$name.jsonl") runs" >&2
}

# the headline: N = 1e5, M = 1e4, one thread; the first 200 steps (4 s of
# flight, groups mostly cruising) and steps 1000-1500 (after 20 s: groups
# crossing each other's paths among the pillars)
bench n1e5-m1e4-early "$reps" --uavs 100000 --obstacles 10000 --steps 200 --threads 1
bench n1e5-m1e4-crowded "$reps" --uavs 100000 --obstacles 10000 --warmup 1000 --steps 500 --threads 1
# two threads, the same flight (this machine has two cores)
bench n1e5-m1e4-crowded-t2 "$reps" --uavs 100000 --obstacles 10000 --warmup 1000 --steps 500 --threads 2

# N from 1e4 to 1e6, one thread: the same forest around every UAV (M = N / 10:
# 1.76 m pillars at 5%), and M held at 1e4 (the pillars grow with the arena)
for n in 10000 100000 1000000; do
  bench "n$n-m$((n / 10))-early" "$reps" --uavs "$n" --obstacles $((n / 10)) --steps 200 --threads 1
  [ $((n / 10)) -eq 10000 ] || bench "n$n-m10000-early" "$reps" --uavs "$n" --obstacles 10000 --steps 200 --threads 1
done
bench n10000-m1000-crowded "$reps" --uavs 10000 --obstacles 1000 --warmup 1000 --steps 500 --threads 1
bench n1000000-m100000-crowded 1 --uavs 1000000 --obstacles 100000 --warmup 1000 --steps 200 --threads 1

# M from 1e3 to 1e5 at N = 1e5, one thread: pillars of 1.76 m (the same forest,
# in a larger arena), and the default world (5% of the swarm's square: the
# pillars shrink as M grows)
for m in 1000 10000 100000; do
  bench "n1e5-m$m-size1.76-early" "$reps" --uavs 100000 --obstacles "$m" --pillar-size 1.76 --steps 200 --threads 1
  bench "n1e5-m$m-size1.76-crowded" "$reps" --uavs 100000 --obstacles "$m" --pillar-size 1.76 --warmup 1000 --steps 500 --threads 1
  bench "n1e5-m$m-early" "$reps" --uavs 100000 --obstacles "$m" --steps 200 --threads 1
done

# peak memory of a million UAVs
/usr/bin/time -v "$tf" bench --uavs 1000000 --obstacles 10000 --steps 50 --threads 1 >"$raw/n1e6-memory.jsonl" 2>"$raw/n1e6-memory.time.txt"
grep -E 'Maximum resident' "$raw/n1e6-memory.time.txt" >&2

# microbenchmarks, instructions per controller decision
"$build/bench/triflock_microbench" --benchmark_min_time=0.5 >"$raw/microbench.txt" 2>&1
BUILD="$build" tools/controller-instructions.sh >"$raw/controller-instructions.txt"

# the shipped scenarios' speed: sim_time_s / wall_time_s of `triflock run`
: >"$raw/scenarios.txt"
for s in lattice-63 paper-five-uavs; do
  for _ in $(seq 3); do
    dir=$(mktemp -d)
    start=$(date +%s.%N)
    "$tf" run "scenarios/$s.yaml" -o "$dir" -q || true
    end=$(date +%s.%N)
    python3 -c "import json,sys; m=json.load(open('$dir/metrics.json')); print('$s', m['sim_time_s'], m['wall_time_s'], round(m['sim_time_s']/m['wall_time_s']), 'process_s', round($end-$start, 3))" >>"$raw/scenarios.txt"
    rm -rf "$dir"
  done
done
cat "$raw/scenarios.txt" >&2
