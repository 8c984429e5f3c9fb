# A partition standing on the floor, then a slab hanging from the ceiling, with scattered starts and
# waypoints (from `triflock worlds`, batch seed 1, world 114): a follower that met the partition
# after the leader had passed over it stays behind with the memoryless rules and retraces the
# leader's trail with planning memory (docs/algorithm.md §12).
format: triflock/1
name: partition-then-slab
seed: 57831
sim:      { max_time: 280 }
arena:    { min: [-2.5, -6.5, 0], max: [21, 6.5, 3.5] }
swarm:
  count: 3
  leader_start: [0, 0, 1.1]
  starts:
    - [0, 0, 1.1]
    - [-1.1, 2.4, 0.9]
    - [-1, 5.7, 0.9]
mission:
  waypoints:
    - [8.6, -4, 0.9]
    - [18, 0.6, 1.4]
obstacles:
  - box: { min: [4.72, -6.5, 0], max: [5.39, 6.5, 2.2] }
  - box: { min: [11.82, -6.5, 1.2], max: [12.38, 6.5, 3.5] }
