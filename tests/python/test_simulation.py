# triflock.Simulation: stepping, the zero-copy views, faults and goals.
import gc

import numpy as np
import pytest

import triflock
from conftest import SCENARIOS


def test_steps_and_time(free_space):
    sim = triflock.Simulation(free_space)
    assert (sim.time, sim.steps, sim.done, sim.count) == (0.0, 0, False, 5)
    assert sim.step() == 1 and sim.step(9) == 9
    assert sim.steps == 10 and sim.time == pytest.approx(10 * free_space.dt)
    while not sim.done:
        sim.step(1000)
    assert sim.success and sim.step(5) == 0
    m = sim.metrics()
    assert m["success"] and m["goals_reached"] == 5 and m["steps"] == sim.steps
    assert set(m) >= {"uav_count", "sim_time_s", "collisions", "path_length_m", "formation_error_m", "swarm"}


def test_positions_are_a_read_only_view_that_follows_the_flight(paper):
    sim = triflock.Simulation(paper)
    p = sim.positions
    assert p.shape == (5, 3) and p.dtype == np.float64 and p.flags.c_contiguous
    assert not p.flags.writeable and not p.flags.owndata
    assert p.base is sim  # the array keeps the simulation alive
    with pytest.raises(ValueError):
        p[0, 0] = 1.0
    start = p.copy()
    sim.step(50)
    assert np.shares_memory(p, sim.positions)
    assert p.__array_interface__["data"][0] == sim.positions.__array_interface__["data"][0]
    assert not np.array_equal(p, start)  # the same array, moved with the swarm
    assert p[0, 0] > start[0, 0]


def test_velocities_are_the_last_steps_displacement(paper):
    sim = triflock.Simulation(paper)
    v = sim.velocities
    assert not v.any() and not v.flags.writeable and v.base is sim
    sim.step(30)
    before = sim.positions.copy()
    sim.step()
    assert np.allclose(v, (sim.positions - before) / sim.dt, atol=1e-9)
    assert 0 < np.linalg.norm(v[0]) <= 0.5 + 1e-6  # at most uav.speed: the leader cruises


def test_modes_leaders_and_sensors(paper):
    sim = triflock.Simulation(paper)
    modes, leaders, sensors = sim.modes, sim.leaders, sim.sensors
    assert modes.dtype == np.uint8 and leaders.dtype == np.int32 and sensors.shape == (5, 6)
    for a in (modes, leaders, sensors, sim.following):
        assert not a.flags.writeable and a.base is sim
    assert list(leaders) == [-1, 0, 0, 1, 1]  # the paper's two triangles
    assert triflock.MODES[:3] == ("cruise", "avoid_easy", "avoid_medium") and triflock.MODES[-1] == "failed"
    assert triflock.SENSORS == ("front", "back", "left", "right", "top", "bottom")
    sim.step()
    assert sim.mode_names == [triflock.MODES[m] for m in modes]
    # the cabinet ahead of the leader shows in its front sensor, then avoidance
    seen = False
    while not sim.done and sim.time < 20:
        sim.step()
        seen = seen or np.isfinite(sensors[0, 0])
    assert seen and (sensors[np.isfinite(sensors)] <= 0.5 + 1e-6).all()  # sensors.range
    assert (sensors[np.isfinite(sensors)] >= 0).all()


def test_a_view_outlives_its_name(paper):
    sim = triflock.Simulation(paper)
    p = sim.positions
    sim.step(10)
    expected = p.copy()
    del sim
    gc.collect()
    assert np.array_equal(p, expected)


def test_the_same_flight_on_any_thread_count(paper):
    one, two = triflock.Simulation(paper, threads=1), triflock.Simulation(paper, threads=2)
    assert two.threads == 2
    for sim in (one, two):
        sim.step(400)
    assert np.array_equal(one.positions, two.positions) and np.array_equal(one.modes, two.modes)


def test_a_seed_loads_the_scenario_again():
    lossy = triflock.load(SCENARIOS / "lossy-radio.yaml")  # 30% of the messages lost, drawn from the seed
    a, b = triflock.Simulation(lossy, seed=1), triflock.Simulation(lossy, seed=2)
    a.step(600)
    b.step(600)
    assert not np.array_equal(a.positions, b.positions)


def test_fail_brings_a_uav_down(paper):
    sim = triflock.Simulation(paper)
    sim.step(100)
    sim.fail(3)
    sim.step(200)
    assert triflock.MODES[sim.modes[3]] == "failed"
    assert sim.positions[3, 2] == pytest.approx(paper.arena[0][2] + 0.1)  # on the floor (uav.radius)
    assert sim.metrics()["faults"]["uav_failures"] == 1
    with pytest.raises(IndexError):
        sim.fail(5)


def test_set_goal_moves_the_team_goal(free_space):
    sim = triflock.Simulation(free_space)
    sim.set_goal(0, [12.0, -1.0, 1.0])
    assert np.allclose(sim.goals[0], [12.0, -1.0, 1.0])
    while not sim.done:
        sim.step(1000)
    assert sim.success
    assert np.linalg.norm(sim.positions[0] - [12.0, -1.0, 1.0]) <= free_space.accuracy
    with pytest.raises(ValueError):
        sim.set_goal(1, [99.0, 0.0, 1.0])  # outside the arena


def test_set_goal_gives_a_follower_its_own_goal(free_space):
    sim = triflock.Simulation(free_space)
    sim.set_goal(4, [11.0, -2.0, 0.6])
    while not sim.done:
        sim.step(1000)
    assert sim.success
    assert np.linalg.norm(sim.positions[4] - [11.0, -2.0, 0.6]) <= free_space.accuracy
