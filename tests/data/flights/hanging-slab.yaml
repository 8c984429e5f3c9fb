# A slab hanging from the arena's ceiling down to 1.0 m, across its whole width:
# the way on is under it. The memoryless rules climb (no way over), follow it
# to the arena's faces and round the arena for ever; with planning memory the
# leader, having met both side faces at its altitude, tries the lowest
# altitude and passes under (docs/algorithm.md §12).
format: triflock/1
name: hanging-slab
seed: 1
sim:      { max_time: 150 }
arena:    { min: [-2, -4, 0], max: [12, 4, 3] }
swarm:
  count: 3
  leader_start: [0, 0, 1.4]
mission:
  goal: [10, 0.5, 1.5]
obstacles:
  - box: { min: [4, -4, 1.0], max: [4.6, 4, 3] }
