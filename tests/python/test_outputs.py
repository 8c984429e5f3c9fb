# triflock.run, worlds and sweep against the command line's bytes.
import json
import re
import time

import pandas as pd
import pytest

import triflock
from conftest import SCENARIOS, cli

WALL = re.compile(rb'"wall_time_s": ?[0-9.e+-]+')


def same_but_wall_time(a, b):
    return WALL.sub(b"", a.read_bytes()) == WALL.sub(b"", b.read_bytes())


@pytest.mark.parametrize("name,seed,sets", [
    ("paper-five-uavs", 1, {}),
    ("lossy-radio", 7, {}),
    ("follower-failure", 3, {"output": "{every: 5, trajectory: hdf5}"}),
    ("forest-15", 2, {"swarm.count": 9}),
])
def test_run_writes_the_command_lines_bytes(tmp_path, name, seed, sets):
    path = SCENARIOS / f"{name}.yaml"
    metrics = triflock.run(triflock.load(path, set=sets), tmp_path / "py", seed=seed, threads=2)
    args = [f"--set={s}" for s in triflock._overrides(sets)]
    status = cli("run", path, "-o", tmp_path / "cli", "--seed", seed, "-q", "--threads", 1, *args, check=False)
    assert status.returncode == (0 if metrics["success"] else 1)
    files = sorted(p.name for p in (tmp_path / "cli").iterdir())
    assert files == sorted(p.name for p in (tmp_path / "py").iterdir())
    assert "metrics.json" in files and "report.html" in files
    for f in files:
        a, b = tmp_path / "cli" / f, tmp_path / "py" / f
        if f in ("metrics.json", "report.html"):
            assert same_but_wall_time(a, b), f
        else:
            assert a.read_bytes() == b.read_bytes(), f  # trajectory.h5 too
    assert metrics["run_dir"] == str(tmp_path / "py")
    assert {k: v for k, v in metrics.items() if k not in ("run_dir", "wall_time_s")} == \
        {k: v for k, v in json.loads((tmp_path / "cli" / "metrics.json").read_text()).items() if k != "wall_time_s"}


def test_trajectory_h5_is_the_same_a_second_later(tmp_path):
    scenario = triflock.load(SCENARIOS / "free-space.yaml", set={"output.trajectory": "hdf5"})
    triflock.run(scenario, tmp_path / "a")
    time.sleep(1.1)  # HDF5 would record the times of its objects
    triflock.run(scenario, tmp_path / "b")
    assert (tmp_path / "a" / "trajectory.h5").read_bytes() == (tmp_path / "b" / "trajectory.h5").read_bytes()


def test_a_stepped_flight_gives_run_s_metrics(tmp_path, paper):
    metrics = triflock.run(paper, tmp_path)
    sim = triflock.Simulation(paper)
    while not sim.done:
        sim.step(1000)
    stepped = sim.metrics()
    for m in (metrics, stepped):
        m.pop("wall_time_s")
    metrics.pop("run_dir")
    assert stepped == metrics


def test_worlds_are_the_command_lines(tmp_path):
    rows = triflock.worlds(6, seed=11, uavs=[3, 5], out_dir=tmp_path / "py", text=True)
    cli("worlds", "--count", 6, "--seed", 11, "--uavs", "3,5", "-o", tmp_path / "cli")
    for f in sorted((tmp_path / "cli").iterdir()):
        assert f.read_bytes() == (tmp_path / "py" / f.name).read_bytes(), f.name
    frame = pd.DataFrame(rows)
    assert list(frame.columns) == ["name", "uavs", "kind", "optimum_m", "draws", "path", "text"]
    assert len(frame) == 6 and set(frame["uavs"]) <= {3, 5}
    csv = pd.read_csv(tmp_path / "cli" / "worlds.csv")
    assert list(csv["name"]) == list(frame["name"]) and list(csv["optimum_m"]) == pytest.approx(list(frame["optimum_m"]))
    # a generated world loads from its text
    assert triflock.load(rows[0]["text"]).count == rows[0]["uavs"]
    assert triflock.worlds(2, seed=4, kinds=["forest"]) == triflock.worlds(2, seed=4, kinds=["forest"])
    with pytest.raises(ValueError):
        triflock.worlds(1, seed=1, kinds=["jungle"])


def test_sweep_rows_are_sweep_csv(tmp_path):
    triflock.worlds(2, seed=5, uavs=[3], out_dir=tmp_path / "worlds")
    rows = triflock.sweep(tmp_path / "worlds", tmp_path / "py", seeds=(1, 2), jobs=2)
    cli("sweep", tmp_path / "worlds", "--seeds", "1..2", "-j", 2, "-o", tmp_path / "cli", check=False)
    drop_wall = lambda text: [line.rsplit(",", 1)[0] for line in text.splitlines()]
    assert drop_wall((tmp_path / "py" / "sweep.csv").read_text()) == \
        drop_wall((tmp_path / "cli" / "sweep.csv").read_text())
    frame = pd.DataFrame(rows)
    assert len(frame) == 4 and list(frame["seed"]) == [1, 2, 1, 2]
    assert frame["success"].dtype == bool and frame["uav_count"].tolist() == [3, 3, 3, 3]
    assert (tmp_path / "py" / "summary.json").exists()
