# A ceiling with three openings over the way, closed toward the swarm above and
# at its far end below: the way on is up through an opening. Drawn by
# `triflock worlds` (batch seed 1, world 31; docs/worlds.md), max_time raised.
# The paper's memoryless rules follow the far wall for ever; the planning map
# (docs/algorithm.md §12) finds an opening. Shipped as tests/e2e flight too.
format: triflock/1
name: ceiling-openings
seed: 189148
sim:      { max_time: 300 }
arena:    { min: [-2.4, -5.5, 0], max: [15.7, 5.5, 3.5] }
swarm:
  count: 3
  leader_start: [0, 0, 1.1]
mission:
  goal: [12.7, -2, 1.9]
obstacles:
  - box: { min: [3, -5.5, 1.7], max: [5.1, 5.5, 1.95] }
  - box: { min: [6.6, -5.5, 1.7], max: [8.8, 5.5, 1.95] }
  - box: { min: [5.1, -5.5, 1.7], max: [6.6, -2.1, 1.95] }
  - box: { min: [5.1, -1.1, 1.7], max: [6.6, 0.6, 1.95] }
  - box: { min: [5.1, 2.4, 1.7], max: [6.6, 3.5, 1.95] }
  - box: { min: [5.1, 4.7, 1.7], max: [6.6, 5.5, 1.95] }
  - box: { min: [3, -5.5, 1.95], max: [3.1, 5.5, 3.5] }
  - box: { min: [8.7, -5.5, 0], max: [8.8, 5.5, 1.7] }
