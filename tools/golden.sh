#!/usr/bin/env bash
# The golden determinism check (docs/architecture.md, "Determinism"): flies every shipped scenario
# and every test flight at 1, 2 and 3 threads and compares the SHA-256 of trajectory.csv,
# events.jsonl and metrics.json (without wall_time_s) with tests/golden/hashes.txt.
#   tools/golden.sh [--refresh] [--set KEY=VALUE]... [--hashes FILE] [TRIFLOCK_BINARY]
# (default binary: build/triflock; --set is passed to every run; --hashes names the hash file, default
# tests/golden/hashes.txt; tests/golden/hashes-memoryless.txt is checked with --set planner.memory_kib=0,
# the paper's memoryless rules, docs/algorithm.md §12)
# --refresh rewrites tests/golden/hashes.txt from the one-thread runs (after a change of behaviour
# that is meant; commit it on its own and say why the flights moved). Exit 0 when every hash
# matches, 1 with one line per mismatch otherwise.
set -euo pipefail
cd "$(dirname "$0")/.."
refresh=0
golden=tests/golden/hashes.txt
sets=()
while [ $# -gt 0 ]; do
  case $1 in
    --refresh) refresh=1; shift ;;
    --set) sets+=(--set "$2"); shift 2 ;;
    --hashes) golden=$2; shift 2 ;;
    *) break ;;
  esac
done
bin=${1:-build/triflock}
[ -x "$bin" ] || { echo "golden: no triflock binary at $bin" >&2; exit 2; }
work=$(mktemp -d /tmp/triflock-golden.XXXXXX)
trap 'rm -rf "$work"' EXIT

hashes() {  # DIR -> "trajectory.csv HASH" ... (metrics.json without its wall time)
  local dir=$1
  printf 'trajectory.csv %s\n' "$(sha256sum <"$dir/trajectory.csv" | cut -d' ' -f1)"
  printf 'events.jsonl %s\n' "$(sha256sum <"$dir/events.jsonl" | cut -d' ' -f1)"
  printf 'metrics.json %s\n' "$(grep -v '"wall_time_s"' "$dir/metrics.json" | sha256sum | cut -d' ' -f1)"
}

fresh=$work/hashes.txt
: >"$fresh"
status=0
for file in scenarios/*.yaml tests/data/flights/*.yaml; do
  name=$(basename "$file" .yaml)
  for threads in 1 2 3; do
    out=$work/$name-t$threads
    rc=0
    "$bin" run "$file" -o "$out" --quiet --threads "$threads" ${sets[@]+"${sets[@]}"} >/dev/null 2>"$work/stderr" || rc=$?
    if [ "$rc" -ne 0 ] && [ "$rc" -ne 1 ]; then
      echo "golden: $file --threads $threads exited $rc: $(head -1 "$work/stderr")"
      status=1
      continue
    fi
    hashes "$out" | sed "s|^|$file |" >"$out.hashes"
    if [ "$threads" = 1 ]; then
      cat "$out.hashes" >>"$fresh"
    elif ! cmp -s "$out.hashes" "$work/$name-t1.hashes"; then
      echo "golden: $file differs between 1 and $threads threads"
      status=1
    fi
    rm -rf "$out"
  done
done

if [ "$refresh" = 1 ]; then
  { echo "# tools/golden.sh --refresh ${sets[*]:-}: SHA-256 of each flight's outputs (metrics.json without wall_time_s)"
    cat "$fresh"; } >"$golden"
  echo "golden: wrote $golden ($(wc -l <"$fresh") hashes)"
  exit $status
fi
[ -f "$golden" ] || { echo "golden: $golden is missing (tools/golden.sh --refresh)"; exit 1; }
if ! diff <(grep -v '^#' "$golden") "$fresh" >"$work/diff"; then
  grep '^[<>]' "$work/diff" | sed 's/^</golden:   expected/; s/^>/golden:   got     /'
  status=1
fi
[ "$status" = 0 ] && echo "golden: $(wc -l <"$fresh") hashes match at 1, 2 and 3 threads"
exit $status
