# Bring your own controller: a Python function behind the simulator's swarm controller interface.
import numpy as np
import pytest

import triflock


def straight_to_goal(obs):
    return obs["goal"]


def test_called_once_a_step_with_every_uav(free_space):
    seen = []

    def fn(obs):
        seen.append((obs["time"], obs["position"].shape, obs["sensors"].shape, obs["inbox"].shape,
                     obs["inbox_sender"].shape, obs["goal"].shape, obs["leader"].shape))
        return obs["position"]  # hover

    sim = triflock.Simulation(free_space, controller=fn)
    sim.step(7)
    assert len(seen) == 7
    assert [t for t, *_ in seen] == pytest.approx([k * free_space.dt for k in range(7)])
    assert seen[0][1:] == ((5, 3), (5, 6), (5, 3), (5,), (5, 3), (5,))
    assert np.allclose(sim.positions, triflock.Simulation(free_space).positions, atol=1e-6)  # nobody moved


def test_obs_holds_the_uavs_own_inputs(free_space):
    got = {}

    def fn(obs):
        got.update({k: (v.copy() if hasattr(v, "copy") else v) for k, v in obs.items()})
        assert not obs["position"].flags.writeable
        return obs["position"]

    sim = triflock.Simulation(free_space, controller=fn)
    sim.step()
    assert np.allclose(got["position"], sim.positions, atol=1e-6)  # the estimate is the position in float
    assert np.array_equal(got["goal"], sim.goals)
    assert np.allclose(got["goal"][0], [10, 1.5, 1.6])  # the team goal; followers: it plus their slot
    assert list(got["leader"]) == [-1, 0, 0, 1, 1]
    assert np.isinf(got["sensors"]).all() and (got["inbox_sender"] == -1).all() and np.isnan(got["inbox"]).all()


def test_flying_straight_to_the_goals_accomplishes_free_space(free_space):
    sim = triflock.Simulation(free_space, controller=straight_to_goal)
    while not sim.done:
        sim.step(500)
    m = sim.metrics()
    assert m["success"] and m["goals_reached"] == 5 and m["collisions"]["uav_uav"] == 0
    assert np.allclose(sim.positions, sim.goals, atol=free_space.accuracy)
    # straight lines are shorter than any lattice path
    paper_flight = triflock.Simulation(free_space)
    while not paper_flight.done:
        paper_flight.step(1000)
    assert m["path_length_m"]["max"] < paper_flight.metrics()["path_length_m"]["max"]


def test_speed_modes_and_messages(free_space):
    def fn(obs):
        n = len(obs["goal"])
        return {"target": obs["goal"], "speed": 0.25, "send": np.ones(n, bool), "mode": np.full(n, 5)}

    sim = triflock.Simulation(free_space, controller=fn)
    inboxes = []
    sim.step(3)
    assert np.linalg.norm(sim.velocities[0]) == pytest.approx(0.25, abs=1e-6)
    assert triflock.MODES[sim.modes[0]] == "boost"
    m = sim.metrics()["messages"]
    assert m["sent"] == 15 and m["delivered"] == 8  # four followers hear their leader after the first step

    senders = []
    sim2 = triflock.Simulation(free_space, controller=lambda obs: (senders.append(obs["inbox_sender"].copy()),
                                                                   fn(obs))[1])
    sim2.step(2)
    assert list(senders[1]) == [-1, 0, 0, 1, 1]


def test_a_bad_result_raises_once_the_step_is_over(free_space):
    sim = triflock.Simulation(free_space, controller=lambda obs: np.zeros((2, 3)))
    with pytest.raises(ValueError, match="5 x 3"):
        sim.step(10)
    assert sim.steps == 1  # the UAVs hovered for that step, and the flight stopped there

    sim = triflock.Simulation(free_space, controller=lambda obs: {"goal": obs["goal"]})
    with pytest.raises(ValueError, match="target"):
        sim.step()
    sim = triflock.Simulation(free_space, controller=lambda obs: np.full((5, 3), np.nan))
    with pytest.raises(ValueError, match="not finite"):
        sim.step()


def test_an_exception_in_the_controller_reaches_the_caller(free_space):
    def fn(obs):
        raise KeyError("boom")

    sim = triflock.Simulation(free_space, controller=fn)
    with pytest.raises(KeyError, match="boom"):
        sim.step()
    with pytest.raises(TypeError):
        triflock.Simulation(free_space, controller=42)


def test_a_controller_cannot_step_its_own_flight(free_space):
    sims = []
    sim = triflock.Simulation(free_space, controller=lambda obs: sims[0].step() and obs["goal"])
    sims.append(sim)
    with pytest.raises(RuntimeError, match="during a step"):
        sim.step()
    assert sim.steps == 1


def test_a_python_controller_flies_on_one_thread(free_space):
    sim = triflock.Simulation(free_space, threads=2, controller=straight_to_goal)
    assert sim.threads == 1
