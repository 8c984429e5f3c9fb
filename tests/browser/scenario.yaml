# The browser test's run: the paper's five UAVs past a pillar and a box, short enough to run in seconds.
format: triflock/1
name: browser-test
seed: 1
sim: { dt: 0.02, max_time: 60 }
arena: { min: [-3, -4, 0], max: [10, 4, 3] }
swarm: { count: 5, leader_start: [0, 0, 1.2] }
mission: { goal: [8, 0, 1.2] }
obstacles:
  - pillar: { at: [4, 2.2], size: 0.3, height: 3 }
  - box: { min: [6, -3.5, 0], max: [6.5, -2.5, 1.5] }
