# Two rows of cups open toward the swarm, each row on the way to a waypoint (from `triflock
# worlds`, batch seed 3, world 338). The leader backs out of the cups and goes round; with the
# paper's memoryless rules (planner.memory_kib: 0) three followers that met the cups' walls
# after it never find the way out, with planning memory they retrace the leader's trail
# (docs/algorithm.md §12).
format: triflock/1
name: double-cup
seed: 933660
sim:      { max_time: 280 }
arena:    { min: [-3.2, -4, 0], max: [24.4, 4, 3.5] }
swarm:
  count: 5
  leader_start: [0, 0, 1.5]
mission:
  waypoints:
    - [8.6, 1.7, 0.8]
    - [21.4, -0.8, 1.6]
obstacles:
  - box: { min: [4.6, -2.4, 0], max: [4.7, 2.9, 3.5] }
  - box: { min: [3.2, 2.8, 0], max: [4.7, 2.9, 3.5] }
  - box: { min: [3.2, -2.4, 0], max: [4.7, -2.3, 3.5] }
  - box: { min: [6.8, -3.7, 0], max: [6.9, 0.6, 1.5] }
  - box: { min: [5.3, 0.5, 0], max: [6.9, 0.6, 1.5] }
  - box: { min: [5.3, -3.7, 0], max: [6.9, -3.6, 1.5] }
  - box: { min: [6.6, -1.9, 0], max: [6.7, 3.1, 2.9] }
  - box: { min: [5.4, 3, 0], max: [6.7, 3.1, 2.9] }
  - box: { min: [5.4, -1.9, 0], max: [6.7, -1.8, 2.9] }
  - box: { min: [15, -2.2, 0], max: [15.1, 1, 3.5] }
  - box: { min: [12.9, 0.9, 0], max: [15.1, 1, 3.5] }
  - box: { min: [12.9, -2.2, 0], max: [15.1, -2.1, 3.5] }
  - box: { min: [14.7, -1.5, 0], max: [14.8, 3.3, 2.9] }
  - box: { min: [12.4, 3.2, 0], max: [14.8, 3.3, 2.9] }
  - box: { min: [12.4, -1.5, 0], max: [14.8, -1.4, 2.9] }
