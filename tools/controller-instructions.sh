#!/usr/bin/env bash
# Instructions per controller decision over the shipped scenarios, counted by
# valgrind --tool=callgrind: every controller tick that decides a new lattice
# coordinate is recorded, replayed alone, and dumped on its own; callgrind
# collects only inside core::ControllerStep (callees included). Prints, per
# scenario and over all of them, the median and the worst case.
#   tools/controller-instructions.sh [SCENARIO...]     (default: scenarios/*.yaml)
# Environment: BUILD (build folder, default build-perf), KEEP=1 keeps the profile.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD:-build-perf}
command -v valgrind >/dev/null || { echo "valgrind is not installed (apt-get install valgrind)" >&2; exit 2; }
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target triflock_decision_replay >/dev/null
[ $# -gt 0 ] || set -- scenarios/*.yaml

profile=$(mktemp /tmp/triflock-decisions.XXXXXX)
counts=$(mktemp /tmp/triflock-counts.XXXXXX)
trap '[ "${KEEP:-0}" = 1 ] || rm -f "$profile" "$counts"' EXIT
valgrind --tool=callgrind --instr-atstart=no --collect-atstart=no \
  --toggle-collect='triflock::core::ControllerStep*' --combine-dumps=yes --dump-instr=no --dump-line=no \
  --callgrind-out-file="$profile" "$build/bench/triflock_decision_replay" "$@" >"$counts" 2>/dev/null
[ "${KEEP:-0}" = 1 ] && echo "profile: $profile" >&2

# one dump ("part", triggered by the driver's client request) per decision,
# in order; the driver printed how many decisions each scenario had
awk '/^desc: Trigger:/ {request = ($3 == "Client")} /^summary:/ && request {print $2}' "$profile" >"$profile.ir"
trap '[ "${KEEP:-0}" = 1 ] || rm -f "$profile" "$counts" "$profile.ir"' EXIT
stats() {  # stdin: one count a line -> "decisions median p99 worst mean"
  sort -n | awk '{v[NR] = $1; s += $1} END {
    if (NR == 0) { print "0 - - - -"; exit }
    m = (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2
    p = v[int(0.99 * (NR - 1)) + 1]
    printf "%d %d %d %d %.0f\n", NR, m, p, v[NR], s / NR }'
}
printf '%-22s %10s %8s %8s %8s %8s\n' scenario decisions median p99 worst mean
first=1
while read -r name n _; do
  name=${name%:}
  [ "$name" = replayed ] && continue
  printf '%-22s %10s %8s %8s %8s %8s\n' "$(basename "$name" .yaml)" \
    $(tail -n +"$first" "$profile.ir" | head -n "$n" | stats)
  first=$((first + n))
done <"$counts"
printf '%-22s %10s %8s %8s %8s %8s\n' "all" $(stats <"$profile.ir")
echo "(x86-64 instructions of one core::ControllerStep call that decides, callees included; $(uname -m), $(${CXX:-c++} --version | head -1))"
