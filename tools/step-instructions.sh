#!/usr/bin/env bash
# Counts the x86-64 instructions of the simulation steps of a small bench world
# under valgrind's callgrind (N = 10^4 UAVs, M = 10^3 pillars, 150 steps, one
# thread) and prints them per UAV-step, overall and for the main functions.
# Unlike wall time on a shared machine, the count is the same from run to run,
# so it shows what an optimisation saves. (Lines inlined from a header count
# under that header.)
#   BUILD=build tools/step-instructions.sh [UAVS] [OBSTACLES] [STEPS]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD:-build}
uavs=${1:-10000}
obstacles=${2:-1000}
steps=${3:-150}
command -v valgrind >/dev/null || { echo "step-instructions: valgrind is missing (apt-get install -y valgrind)" >&2; exit 2; }
out=$(mktemp)
trap 'rm -f "$out"' EXIT
valgrind --tool=callgrind --callgrind-out-file="$out" --collect-atstart=no '--toggle-collect=*Simulation::Step*' \
  "$build/triflock" bench --uavs "$uavs" --obstacles "$obstacles" --warmup 0 --steps "$steps" --threads 1 >/dev/null 2>&1
python3 - "$out" "$uavs" "$steps" <<'PY'
import re, subprocess, sys
path, uavs, steps = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
per = uavs * steps
text = subprocess.run(["callgrind_annotate", path], capture_output=True, text=True).stdout
total = int(re.search(r"([\d,]+) \(100\.0%\)\s+PROGRAM TOTALS", text).group(1).replace(",", ""))
print(f"instructions per UAV-step: {total / per:.1f}  ({uavs} UAVs, {steps} steps, callgrind; below: the functions' own counts)")
shown = 0
for line in text.splitlines():
    m = re.match(r"\s*([\d,]+) \(\s*[\d.]+%\)\s+(\S+)", line)
    if not m or "triflock::" not in m.group(2) or "PROGRAM" in line:
        continue
    name = re.sub(r"^(?:\?\?\?|[^:]*\.(?:cpp|hpp|h)):", "", line.split(")", 1)[1].strip())
    name = re.sub(r" \[.*\]$", "", name)
    name = re.sub(r"\(.*", "", name.replace("(anonymous namespace)::", "")) if "lambda" not in name else name[:90]
    print(f"  {int(m.group(1).replace(',', '')) / per:8.1f}  {name}")
    shown += 1
    if shown == 14:
        break
PY
