#!/usr/bin/env python3
"""A small weight study: how planner.weights [A, B, C] (the planner's cost
A·|Δx| + B·|Δy| + C·|Δz|, docs/algorithm.md) change the times to the goals,
over three shipped scenarios and three random worlds, with the Python module
(docs/python.md). Writes runs/weights/weights.png (and weights.csv) and prints where.

    python3 examples/weights.py [--out DIR]
"""
import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

import triflock  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
WEIGHTS = [[4, 2, 2], [2, 4, 2], [2, 2, 4], [8, 2, 2], [1, 1, 1]]  # [4, 2, 2]: the paper's
SCENARIOS = ["wall-easy", "partition-medium", "forest-15"]


def fly(scenario):
    """Steps a flight to its end; returns its metrics.json dict."""
    sim = triflock.Simulation(scenario)
    while not sim.done:
        sim.step(500)
    return sim.metrics()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=str(ROOT / "runs" / "weights"), help="output folder")
    out = pathlib.Path(parser.parse_args().out)
    out.mkdir(parents=True, exist_ok=True)

    # three random worlds of five UAVs, as `triflock worlds` makes them (the same every time)
    courses = [(name, ROOT / "scenarios" / f"{name}.yaml") for name in SCENARIOS]
    courses += [(w["name"], w["text"]) for w in triflock.worlds(3, seed=7, uavs=[5], kinds=["forest", "walls", "boxes"],
                                                                text=True)]
    rows = []
    for name, source in courses:
        for weights in WEIGHTS:
            m = fly(triflock.load(source, set={"planner.weights": weights}))
            rows.append({
                "scenario": name,
                "weights": str(weights),
                "success": m["success"],
                "time_to_goal_s": m["time_to_goal_s"],
                "completion_time_s": m["completion_time_s"],
                "longest_path_m": m["path_length_m"]["max"],
                "collisions": m["collisions"]["uav_obstacle"] + m["collisions"]["uav_uav"],
            })
            print(f"{name:18s} weights {str(weights):10s} success {m['success']!s:5s} "
                  f"team goal {m['time_to_goal_s'] or float('nan'):6.1f} s, "
                  f"every goal {m['completion_time_s'] or float('nan'):6.1f} s")
    table = pd.DataFrame(rows)
    table.to_csv(out / "weights.csv", index=False)

    # by scenario, one bar a weight setting (none: not reached): the team leader at the team
    # goal, and every UAV at its own (followers on their slots, individual goals)
    order = ([name for name, _ in courses], [str(w) for w in WEIGHTS])
    fig, axes = plt.subplots(2, 1, figsize=(10, 7), sharex=True, constrained_layout=True)
    for ax, column, label in zip(axes, ["time_to_goal_s", "completion_time_s"],
                                 ["the team goal reached (s)", "every goal reached (s)"]):
        times = table.pivot(index="scenario", columns="weights", values=column).loc[order[0], order[1]]
        times.plot.bar(ax=ax, width=0.8, rot=20, legend=ax is axes[0])
        ax.set_ylabel(label)
        ax.set_xlabel("")
    axes[0].set_title("planner.weights [A, B, C] against the time a flight takes")
    axes[0].legend(title="weights", ncols=len(WEIGHTS), fontsize="small")
    fig.savefig(out / "weights.png", dpi=120)
    print(f"figure: {out / 'weights.png'}")
    print(f"table:  {out / 'weights.csv'}")


if __name__ == "__main__":
    main()
