# EPBHA "easy": one wall across the way, seen by the front sensor alone.
# The leader side-steps at least half the spacing so its followers clear too.
format: triflock/1
name: wall-easy
arena:    { min: [-3, -4, 0], max: [15, 4, 3] }
swarm:    { count: 5, leader_start: [0, 0, 1.2] }
mission:  { goal: [12, 0, 1.2] }
obstacles:
  - wall: { from: [6, -1.5], to: [6, 1.5], height: 2.2, thickness: 0.1 }
