# triflock.load: the command line's loader, overrides and errors.
import pathlib
import re

import pytest

import triflock
from conftest import INVALID, SCENARIOS, cli


def test_loads_a_file_as_the_command_line_resolves_it(tmp_path):
    s = triflock.load(SCENARIOS / "paper-five-uavs.yaml")
    assert (s.name, s.count, s.seed) == ("paper-five-uavs", 5, 1)
    cli("run", SCENARIOS / "paper-five-uavs.yaml", "-o", tmp_path, "-q")
    assert s.yaml == (tmp_path / "scenario.resolved.yaml").read_text()


def test_a_str_path_and_a_pathlike_load_the_same():
    a = triflock.load(str(SCENARIOS / "forest-15.yaml"))
    b = triflock.load(pathlib.Path(SCENARIOS / "forest-15.yaml"))
    assert a.yaml == b.yaml and a.source == b.source


def test_loads_text():
    text = (SCENARIOS / "free-space.yaml").read_text()
    s = triflock.load(text)
    assert s.source == "<string>" and s.name == "free-space" and s.count == 5
    nameless = triflock.load(re.sub(r"(?m)^name:.*$", "", text))
    assert nameless.name == "scenario"
    flow = triflock.load("{format: triflock/1, arena: {min: [0, 0, 0], max: [9, 3, 3]}, swarm: {count: 3, "
                         "leader_start: [1, 1.5, 1]}, mission: {goal: [8, 1.5, 1]}}")
    assert flow.count == 3


def test_overrides_are_the_command_lines_set(tmp_path):
    s = triflock.load(SCENARIOS / "lattice-63.yaml",
                      set={"swarm.count": 15, "planner.weights": [2, 4, 2], "sim.max_time": 0.5})
    assert s.count == 15 and s.max_time == 0.5
    assert s.overrides == ["swarm.count=15", "planner.weights=[2, 4, 2]", "sim.max_time=0.5"]
    cli("run", SCENARIOS / "lattice-63.yaml", "-o", tmp_path, "-q", "--set", "swarm.count=15",
        "--set", "planner.weights=[2,4,2]", "--set", "sim.max_time=0.5", check=False)
    assert s.yaml == (tmp_path / "scenario.resolved.yaml").read_text()
    # the strings form (values are YAML)
    t = triflock.load(SCENARIOS / "lattice-63.yaml", set=["swarm.count=15", "planner.weights=[2,4,2]"])
    assert t.count == 15 and "weights: [2, 4, 2]" in t.yaml


def test_seed_replaces_the_scenarios():
    assert triflock.load(SCENARIOS / "free-space.yaml", seed=42).seed == 42


def test_errors_carry_file_line_column_and_key():
    with pytest.raises(triflock.ScenarioError) as info:
        triflock.load(SCENARIOS / "paper-five-uavs.yaml", set={"swarm.spacing": 0.3})
    e = info.value
    assert (e.file, e.line, e.key) == ("--set", 1, "swarm.spacing")
    assert e.column == len("swarm.spacing=") + 1
    assert e.message == "must exceed sensors.range (0.5)"
    assert str(e) == f"--set:1:{e.column}: swarm.spacing: must exceed sensors.range (0.5)"
    assert isinstance(e, ValueError)


def test_a_text_error_is_placed_in_the_text():
    with pytest.raises(triflock.ScenarioError) as info:
        triflock.load("format: triflock/1\narena: {min: [0, 0, 0], max: [1, 1]}\n")
    e = info.value
    assert (e.file, e.line, e.column, e.key) == ("<string>", 2, 30, "arena.max")


def test_an_unknown_key_and_a_missing_file():
    with pytest.raises(triflock.ScenarioError) as info:
        triflock.load(SCENARIOS / "free-space.yaml", set={"swarm.cuont": 3})
    assert info.value.key == "swarm.cuont"
    with pytest.raises(triflock.ScenarioError) as info:
        triflock.load("no/such/scenario.yaml")
    assert info.value.file == "no/such/scenario.yaml" and info.value.line == 0


@pytest.mark.parametrize("path", sorted(INVALID.glob("*.yaml")), ids=lambda p: p.name)
def test_every_invalid_file_fails_as_triflock_validate_says(path):
    expect = re.match(r"# expect: (\d+):(\d+) ?(.*)", path.read_text(errors="replace").splitlines()[0])
    with pytest.raises(triflock.ScenarioError) as info:
        triflock.load(path)
    e = info.value
    assert (e.line, e.column, e.key) == (int(expect[1]), int(expect[2]), expect[3])
    validate = cli("validate", path, check=False)
    assert validate.returncode == 2
    assert validate.stderr.rstrip("\n") == str(e)
