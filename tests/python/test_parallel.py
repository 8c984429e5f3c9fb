# ParallelEnv: PettingZoo's parallel-API conventions, without PettingZoo.
import gc
import weakref

import numpy as np
import pytest

import triflock


def test_the_parallel_loop_reaches_the_goals(free_space):
    env = triflock.ParallelEnv(free_space)
    assert env.possible_agents == [f"uav_{i}" for i in range(5)] and env.agents == []
    observations, infos = env.reset(seed=3)
    assert env.agents == env.possible_agents and set(observations) == set(infos) == set(env.agents)
    o = observations["uav_0"]
    assert set(o) == set(env.observation_space("uav_0"))
    assert o["position"].shape == (3,) and o["sensors"].shape == (6,) and np.allclose(o["goal"], [10, 1.5, 1.6])
    assert env.action_space("uav_0")["shape"] == (3,)
    total = dict.fromkeys(env.agents, 0.0)
    done_at = {}
    rounds = 0
    while env.agents:
        actions = {a: observations[a]["goal"] for a in env.agents}
        observations, rewards, terminations, truncations, infos = env.step(actions)
        rounds += 1
        assert set(rewards) == set(terminations) == set(truncations) == set(observations)
        for a, r in rewards.items():
            total[a] += r
            if terminations[a]:
                done_at[a] = rounds
        assert not any(truncations.values())
    assert set(done_at) == set(env.possible_agents)
    start = np.linalg.norm(np.array([0, 0, 1.2]) - [10, 1.5, 1.6])
    assert total["uav_0"] == pytest.approx(start, abs=0.11)  # the reward: metres of progress
    assert env.sim.metrics()["success"]


def test_offsets_missing_agents_and_truncation(free_space):
    env = triflock.ParallelEnv(free_space, action="offset", steps_per_action=5, max_steps=3)
    observations, _ = env.reset()
    start = env.state()
    _, rewards, terminations, truncations, _ = env.step({"uav_0": [0.05, 0, 0]})
    assert env.state()[0] == pytest.approx(start[0] + [0.05, 0, 0], abs=1e-6)
    assert np.allclose(env.state()[1:], start[1:], atol=1e-9)  # no action: hover
    assert rewards["uav_0"] > 0 and rewards["uav_1"] == pytest.approx(0, abs=1e-9)
    env.step({})
    _, _, terminations, truncations, _ = env.step({})
    assert all(truncations.values()) and not any(terminations.values()) and env.agents == []
    env.reset()
    with pytest.raises(ValueError):
        env.step({"uav_0": [1, 2]})


def test_the_same_seed_the_same_episode(free_space):
    def episode():
        env = triflock.ParallelEnv(triflock.load(free_space.yaml), steps_per_action=7)
        obs, _ = env.reset(seed=5)
        for _ in range(20):
            obs, *_ = env.step({a: obs[a]["goal"] + [0, 0.3, 0] for a in env.agents})
        return env.state()

    assert np.array_equal(episode(), episode())


def test_an_env_is_freed_when_dropped(free_space):
    env = triflock.ParallelEnv(free_space)
    env.reset()
    env.step({})
    dead = weakref.ref(env)
    del env
    gc.collect()
    assert dead() is None
