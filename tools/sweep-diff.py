#!/usr/bin/env python3
"""Compares two `triflock sweep` folders flown over the same worlds (docs/worlds.md, "Comparing two
controllers").

    tools/sweep-diff.py BEFORE AFTER [WORLDS_CSV ...]

BEFORE and AFTER are sweep output folders (each with its sweep.csv). The WORLDS_CSV files are the
`worlds.csv` of the `triflock worlds` folders swept: they give each world's kind and six-direction
optimum. Without them the kind is read from the world's name (wNNNN-KIND-UAVS) and the path ratio
from sweep.csv's own `path_ratio` column.

Prints the successes before and after, the flights that turned either way (by name, with their UAVs
at their goals), the successes by kind and by swarm size, and the leader's path over the optimum
(median and p90 over the flights whose leader reached the goal). Exit 0, or 2 when a folder or file
cannot be read, or when the two sweeps did not fly the same runs.
"""
import csv
import math
import sys
from collections import defaultdict


def fail(message):
    print(f"sweep-diff: {message}", file=sys.stderr)
    sys.exit(2)


def read_csv(path):
    try:
        with open(path, newline="") as f:
            return list(csv.DictReader(f))
    except OSError as e:
        fail(f"{path}: {e.strerror}")


def read_worlds(paths):
    kinds, optima = {}, {}
    for path in paths:
        for row in read_csv(path):
            kinds[row["name"]] = row["kind"]
            if row.get("optimum_m"):
                optima[row["name"]] = float(row["optimum_m"])
    return kinds, optima


def quantile(values, q):
    if not values:
        return math.nan
    values = sorted(values)
    return values[min(len(values) - 1, int(q * len(values)))]


def path_ratios(rows, optima):
    ratios = []
    for row in rows:
        if not row["time_to_goal_s"]:
            continue  # the leader never reached the goal
        name = row["scenario"]
        if name in optima and optima[name] > 0:
            ratios.append(float(row["leader_path_m"]) / optima[name])
        elif row.get("path_ratio"):
            ratios.append(float(row["path_ratio"]))
    return ratios


def main(argv):
    if len(argv) < 3:
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        return 2
    before_dir, after_dir, worlds = argv[1], argv[2], argv[3:]
    kinds, optima = read_worlds(worlds)
    before = {(r["scenario"], r["seed"]): r for r in read_csv(f"{before_dir}/sweep.csv")}
    after = {(r["scenario"], r["seed"]): r for r in read_csv(f"{after_dir}/sweep.csv")}
    if before.keys() != after.keys():
        fail(f"{before_dir} and {after_dir} did not fly the same runs "
             f"({len(before.keys() - after.keys())} only before, {len(after.keys() - before.keys())} only after)")

    def kind(name):
        return kinds.get(name) or (name.split("-")[1] if name.count("-") >= 2 else "?")

    won, lost = [], []
    by_kind = defaultdict(lambda: [0, 0, 0])  # succeeded before, after, runs
    by_size = defaultdict(lambda: [0, 0, 0])
    for key in sorted(before):
        b, a = before[key], after[key]
        sb, sa = int(b["success"]), int(a["success"])
        for table, k in ((by_kind, kind(key[0])), (by_size, int(b["uav_count"]))):
            table[k][0] += sb
            table[k][1] += sa
            table[k][2] += 1
        if sb != sa:
            (won if sa else lost).append(f"{key[0]} ({b['goals_reached']} -> {a['goals_reached']} of {b['uav_count']})")

    runs = len(before)
    total_before = sum(v[0] for v in by_kind.values())
    total_after = sum(v[1] for v in by_kind.values())
    print(f"succeeded: {total_before} -> {total_after} of {runs} ({total_after - total_before:+d}; "
          f"{len(won)} won, {len(lost)} lost)")
    for label, names in (("won", won), ("lost", lost)):
        for name in names:
            print(f"  {label}: {name}")
    print("by kind: " + ", ".join(f"{k} {v[0]} -> {v[1]} of {v[2]}" for k, v in sorted(by_kind.items())))
    print("by swarm size: " + ", ".join(f"{k} {v[0]} -> {v[1]} of {v[2]}" for k, v in sorted(by_size.items())))
    for label, rows in (("before", before.values()), ("after", after.values())):
        r = path_ratios(rows, optima)
        print(f"leader path / optimum, {label}: median {quantile(r, 0.5):.3f}, p90 {quantile(r, 0.9):.3f} "
              f"({len(r)} flights)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
