"""A multi-agent environment with the conventions of PettingZoo's parallel API
(docs/python.md, "A multi-agent loop"), without depending on PettingZoo or
gymnasium: every UAV is an agent, all act at once.

    env = triflock.ParallelEnv(triflock.load("scenarios/free-space.yaml"))
    observations, infos = env.reset(seed=1)
    while env.agents:
        actions = {a: my_policy(observations[a]) for a in env.agents}
        observations, rewards, terminations, truncations, infos = env.step(actions)

An action is a commanded coordinate [x, y, z] (m; action="target", the default) or a
displacement from where the UAV is (action="offset"); an agent left out of `actions`
hovers. One env step flies `steps_per_action` simulator steps (default: the time one
lattice step takes at uav.speed) toward it.
"""

import weakref

import numpy as np

from ._triflock import MODES, SENSORS, Simulation

_FAILED = MODES.index("failed")


class ParallelEnv:
    metadata = {"name": "triflock_parallel_v0", "render_modes": []}

    def __init__(self, scenario, action="target", steps_per_action=None, max_steps=None, threads=1,
                 reward=None):
        """scenario: a triflock.Scenario. action: "target" or "offset".
        steps_per_action: simulator steps an env step flies. max_steps: env steps before
        every agent is truncated (default: until the scenario's sim.max_time).
        reward: fn(env, agent, previous_distance, distance) -> float; default: the metres
        of progress toward the agent's goal in this env step, -1 once it has failed.
        """
        if action not in ("target", "offset"):
            raise ValueError('action must be "target" or "offset"')
        self.scenario = scenario
        self.action = action
        self.threads = threads
        self.max_steps = max_steps
        self._reward = reward
        self.possible_agents = [f"uav_{i}" for i in range(scenario.count)]
        self._index = {a: i for i, a in enumerate(self.possible_agents)}
        self.agents = []
        if steps_per_action is None:
            steps_per_action = max(1, round(scenario.lattice_step / scenario.speed / scenario.dt))
        self.steps_per_action = int(steps_per_action)
        self.sim = None
        self._targets = None
        self._obs = None

    # --- the spaces, described (gymnasium is not a dependency)
    def observation_space(self, agent):
        return {
            "position": {"shape": (3,), "dtype": "float64", "unit": "m"},
            "velocity": {"shape": (3,), "dtype": "float64", "unit": "m/s"},
            "sensors": {"shape": (6,), "dtype": "float64", "unit": "m", "order": SENSORS,
                        "nothing": float("inf")},
            "inbox": {"shape": (3,), "dtype": "float64", "unit": "m", "none": "NaN"},
            "goal": {"shape": (3,), "dtype": "float64", "unit": "m"},
        }

    def action_space(self, agent):
        low, high = (np.array(v, dtype=float) for v in self.scenario.arena)
        if self.action == "offset":
            reach = self.scenario.speed * self.scenario.dt * self.steps_per_action
            low, high = np.full(3, -reach), np.full(3, reach)
        return {"shape": (3,), "dtype": "float64", "low": low, "high": high, "meaning": self.action}

    # --- the loop
    def _controller(self, obs):
        self._obs = obs
        if self._targets is None:  # hover where each UAV is
            return obs["position"]
        return self._targets

    def _observations(self):
        positions = self.sim.positions
        velocities = self.sim.velocities
        sensors = self.sim.sensors
        inbox = self._obs["inbox"]
        out = {}
        for agent in self.agents:
            i = self._index[agent]
            out[agent] = {
                "position": positions[i].copy(),
                "velocity": velocities[i].copy(),
                "sensors": sensors[i].copy(),
                "inbox": inbox[i].copy(),
                "goal": self._goals[i].copy(),
            }
        return out

    def _infos(self):
        modes, leaders = self.sim.modes, self.sim.leaders
        return {a: {"mode": MODES[modes[self._index[a]]], "leader": int(leaders[self._index[a]]),
                    "time": self.sim.time} for a in self.agents}

    def _distances(self):
        return np.linalg.norm(self.sim.positions - self._goals, axis=1)

    def reset(self, seed=None, options=None):
        """A new flight (seed: the scenario's seed if None). One hovering step is flown
        first, so that the first observations hold sensor readings."""
        # the controller holds the env weakly: the simulation holds the controller, and a strong
        # reference back would be a cycle through C++ that Python's collector cannot see
        env = weakref.ref(self)
        self.sim = Simulation(self.scenario, threads=self.threads, seed=seed,
                              controller=lambda obs: env()._controller(obs))
        self._targets = None
        self._env_steps = 0
        self.agents = list(self.possible_agents)
        self._goals = self.sim.goals
        self.sim.step(1)
        self._distance = self._distances()
        return self._observations(), self._infos()

    def step(self, actions):
        if self.sim is None:
            raise RuntimeError("step before reset")
        positions = self.sim.positions
        targets = positions.copy()  # an agent without an action hovers
        for agent, action in actions.items():
            i = self._index[agent]
            a = np.asarray(action, dtype=float)
            if a.shape != (3,):
                raise ValueError(f"{agent}: an action is [x, y, z], not shape {a.shape}")
            targets[i] = a + positions[i] if self.action == "offset" else a
        self._targets = targets
        self.sim.step(self.steps_per_action)
        self._env_steps += 1
        self._goals = self.sim.goals

        distance = self._distances()
        modes = self.sim.modes
        accuracy = self.scenario.accuracy
        out_of_time = self.sim.done or (self.max_steps is not None and self._env_steps >= self.max_steps)
        rewards, terminations, truncations = {}, {}, {}
        for agent in self.agents:
            i = self._index[agent]
            failed = modes[i] == _FAILED
            if self._reward is not None:
                rewards[agent] = float(self._reward(self, agent, self._distance[i], distance[i]))
            else:
                rewards[agent] = -1.0 if failed else float(self._distance[i] - distance[i])
            terminations[agent] = bool(failed or distance[i] <= accuracy)
            truncations[agent] = bool(out_of_time and not terminations[agent])
        self._distance = distance
        observations, infos = self._observations(), self._infos()
        self.agents = [a for a in self.agents if not (terminations[a] or truncations[a])]
        return observations, rewards, terminations, truncations, infos

    def state(self):
        """The whole swarm: count x 3 positions (a copy)."""
        return self.sim.positions.copy()

    def render(self):
        return None

    def close(self):
        self.sim = None
