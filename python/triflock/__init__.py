"""triflock from Python: scenarios, flights stepped one at a time, run folders,
random worlds and sweeps (docs/python.md).

    import triflock
    scenario = triflock.load("scenarios/paper-five-uavs.yaml", set={"swarm.count": 15})
    sim = triflock.Simulation(scenario)
    while not sim.done:
        sim.step(50)
        print(sim.time, sim.positions[0])
    print(sim.metrics()["success"])
"""

import csv
import json
import os

from ._triflock import (  # noqa: F401  (the package's API)
    BINARY,
    MODES,
    SENSORS,
    Scenario,
    ScenarioError,
    Simulation,
)
from . import _triflock
from .parallel import ParallelEnv  # noqa: F401

__all__ = [
    "load", "run", "worlds", "sweep", "Scenario", "ScenarioError", "Simulation", "ParallelEnv",
    "MODES", "SENSORS",
]


def _override_value(value):
    # a value as the YAML text of a --set override: strings as they are (they are YAML),
    # anything else as JSON, which is YAML too
    if isinstance(value, str):
        return value
    if hasattr(value, "tolist"):  # numpy arrays and scalars
        value = value.tolist()
    return json.dumps(value)


def _overrides(set):
    if set is None:
        return []
    if isinstance(set, dict):
        return [f"{key}={_override_value(value)}" for key, value in set.items()]
    return [str(item) for item in set]  # already "key.path=value"


def load(source, set=None, seed=None):
    """A scenario from a file or from YAML text, validated as the command line does.

    source: a path (str or os.PathLike) to a format-1 scenario, or its YAML text (a str
        holding a newline, or a {flow mapping}).
    set: overrides applied before validation, as the command line's --set:
        {"swarm.count": 15, "planner.weights": [4, 2, 2]} or ["swarm.count=15", ...].
    seed: replaces the scenario's seed (the command line's --seed).

    Raises ScenarioError (file, line, column, key, message) for bad input.
    """
    overrides = _overrides(set)
    if isinstance(source, os.PathLike):
        return _triflock._load(True, os.fspath(source), overrides, seed)
    if not isinstance(source, str):
        raise TypeError("load: a path or YAML text, not " + type(source).__name__)
    is_text = "\n" in source or source.lstrip().startswith("{")
    return _triflock._load(not is_text, source, overrides, seed)


def _scenario(scenario):
    return scenario if isinstance(scenario, Scenario) else load(scenario)


def run(scenario, out_dir=None, threads=0, seed=None):
    """Flies a scenario with the paper's controller and writes its run folder, the same
    files as `triflock run` (byte for byte but for metrics.json's wall_time_s).

    scenario: a Scenario, or a path or text for load(). out_dir: default runs/<name>.
    Returns the metrics.json dict, plus "run_dir". Ctrl-C writes what was flown (as
    the command line does) and raises KeyboardInterrupt.
    """
    return _triflock._run(_scenario(scenario), "" if out_dir is None else os.fspath(out_dir), threads, seed)


def worlds(count, seed, uavs=None, kinds=None, out_dir=None, text=False):
    """Random, reachable scenarios, as `triflock worlds` makes them (docs/worlds.md).

    Returns one dict a world: name, uavs, kind, optimum_m (the leader's shortest
    clearance-keeping lattice path), draws; with out_dir the files are written there
    (<name>.yaml and worlds.csv) and each row has its "path"; with text=True its
    scenario "text" (for load()). The same arguments give the same worlds.
    """
    return _triflock._worlds(count, seed, None if uavs is None else list(uavs),
                             None if kinds is None else list(kinds),
                             None if out_dir is None else os.fspath(out_dir), text)


_SWEEP_INTS = {"seed", "exit", "success", "uav_count", "goals_reached", "uav_obstacle", "uav_uav",
               "messages_sent"}


def _sweep_value(column, text):
    if text == "":
        return None
    if column == "scenario":
        return text
    if column == "success":
        return text == "1"
    if column in _SWEEP_INTS:
        return int(text)
    return float(text)


def sweep(paths, out_dir, seeds=None, set=None, jobs=0, keep="failed", binary=None):
    """Flies every scenario x seed, as `triflock sweep` does (docs/worlds.md, "Sweeps"),
    and returns sweep.csv's rows as dicts (empty cells None; success a bool).

    paths: scenario files or folders of *.yaml (a str, a path, or a list of them).
    seeds: (A, B) inclusive, "A..B", or A; None: each scenario's own seed.
    set: overrides for every run, as load()'s. jobs: runs at once (0: every core).
    keep: run folders kept under out_dir/runs: "none", "failed" or "all".
    out_dir gets sweep.csv and summary.json, as the command line writes them.
    """
    if isinstance(paths, (str, os.PathLike)):
        paths = [paths]
    if seeds is not None:
        if isinstance(seeds, (tuple, list)):
            seeds = f"{int(seeds[0])}..{int(seeds[1])}"
        else:
            seeds = str(seeds)
    out_dir = os.fspath(out_dir)
    _triflock._sweep([os.fspath(p) for p in paths], seeds, _overrides(set), jobs, keep, out_dir,
                     None if binary is None else os.fspath(binary))
    with open(os.path.join(out_dir, "sweep.csv"), newline="") as f:
        return [{column: _sweep_value(column, value) for column, value in row.items()}
                for row in csv.DictReader(f)]
