#!/usr/bin/env python3
"""What a Python controller costs (docs/python.md, "Bring your own controller"): the time a
step takes with the paper's controller and with Python functions behind the same interface,
for 5 and 1,000 UAVs in an empty arena, one thread.

    PYTHONPATH=build/python python3 bench/python/controller_cost.py
"""
import time

import numpy as np

import triflock

ROOT = __file__.rsplit("/bench/", 1)[0]


def hover(obs):
    return obs["position"]


def vectorised(obs):  # docs/python.md's `cautious`: a few numpy operations on the whole swarm
    target = obs["goal"].copy()
    blocked = obs["sensors"][:, 0] < 0.4
    target[blocked] = obs["position"][blocked] + [0, 0, 0.2]
    return {"target": target, "speed": 0.3}


def per_uav(obs):  # the same decision, a Python loop over the UAVs
    position, sensors, goal = obs["position"], obs["sensors"], obs["goal"]
    target = np.empty_like(goal)
    for i in range(len(goal)):
        if sensors[i, 0] < 0.4:
            target[i] = (position[i, 0], position[i, 1], position[i, 2] + 0.2)
        else:
            target[i] = goal[i]
    return target


def microseconds_a_step(scenario, controller, steps):
    sim = triflock.Simulation(scenario, controller=controller)
    sim.step(10)  # past the first steps' allocations
    best = float("inf")
    for _ in range(3):
        start = time.perf_counter()
        sim.step(steps)
        best = min(best, (time.perf_counter() - start) / steps)
    return best * 1e6


def main():
    # an empty arena, the goal far enough that no flight ends while timed
    def empty(count):
        return triflock.load(f"{ROOT}/scenarios/lattice-63.yaml", set={
            "swarm.count": count, "arena": "{min: [-40, -40, 0], max: [160, 40, 6]}", "obstacles": "[]",
            "mission.goal": "[150, 0, 1.2]", "sim.max_time": 1000})

    worlds = {"5 UAVs": empty(5), "1,000 UAVs": empty(1000)}
    print("| controller | " + " | ".join(worlds) + " |")
    print("|---|" + "---|" * len(worlds))
    for name, controller in [("the paper's (C++)", None), ("Python: hover", hover),
                             ("Python: vectorised numpy", vectorised), ("Python: a loop over the UAVs", per_uav)]:
        cells = []
        for scenario in worlds.values():
            steps = 2000 if scenario.count < 100 else 100
            cells.append(f"{microseconds_a_step(scenario, controller, steps):,.1f} µs")
        print(f"| {name} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
