# The browser test's large run: 1,000 UAVs for 1,000 steps, so the report holds its full frame budget.
format: triflock/1
name: browser-test-large
seed: 1
sim: { dt: 0.02, max_time: 19.98 }
arena: { min: [-45, -26, 0], max: [12, 26, 4] }
swarm: { count: 1000, leader_start: [0, 0, 1.5] }
mission: { goal: [10, 0, 1.5] }
