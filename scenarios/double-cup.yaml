# Two cups in a row, open toward the swarm, each on the way to a waypoint (from `triflock worlds`,
# batch seed 1, world 112). The leader backs out of each and goes round; with the paper's memoryless
# rules (planner.memory_kib: 0) two followers that met the cups' walls after it never find the way
# out, with planning memory they retrace the leader's trail (docs/algorithm.md §12).
format: triflock/1
name: double-cup
seed: 729608
sim:      { max_time: 260 }
arena:    { min: [-3.2, -4, 0], max: [26.3, 4, 3] }
swarm:
  count: 5
  leader_start: [0, 0, 1.2]
mission:
  waypoints:
    - [10.6, 2.4, 0.9]
    - [23.3, -1.7, 2.1]
obstacles:
  - box: { min: [7.8, -3.2, 0], max: [7.9, 1.8, 3] }
  - box: { min: [5.3, 1.7, 0], max: [7.9, 1.8, 3] }
  - box: { min: [5.3, -3.2, 0], max: [7.9, -3.1, 3] }
  - box: { min: [16.1, -3.2, 0], max: [16.2, 1.4, 1.8] }
  - box: { min: [13.2, 1.3, 0], max: [16.2, 1.4, 1.8] }
  - box: { min: [13.2, -3.2, 0], max: [16.2, -3.1, 1.8] }
  - box: { min: [17.4, -3.8, 0], max: [17.5, -0.6, 2.4] }
  - box: { min: [14.9, -0.7, 0], max: [17.5, -0.6, 2.4] }
  - box: { min: [14.9, -3.8, 0], max: [17.5, -3.7, 2.4] }
