# A ceiling over the whole width (its underside at 1.7 m, 0.1 m over the leader's cruise altitude),
# its upper level closed toward the swarm by a wall up to the arena's top, its lower level closed
# at the far end, three openings in the strip across it; the goal (0.9 m) lower than the cruise
# altitude. Made by `triflock worlds --count 1000 --seed 3 --uavs 3,5,15,100` (world 21). The
# leader, blocked by the plate's edge and the wall over it, probes (docs/algorithm.md §12, "The
# vertical probe"): half a metre up for a plate overhead, then down toward the goal's altitude,
# where it is no longer blocked, and it flies in under the plate at 55 s; everyone at the goals at 131 s of 210. Climbing first, it
# rose to the arena's top and swept the wall up there: under the plate at 96 s, all at 203 s.
format: triflock/1
name: entry-wall-3
seed: 197612
sim:      { max_time: 210 }
arena:    { min: [-2.5, -7, 0], max: [15.2, 7, 4] }
swarm:
  count: 3
  leader_start: [0, 0, 1.6]
  starts:
    - [0, 0, 1.6]
    - [-1.2, -1.9, 1.6]
    - [-1, 4.9, 1.8]
mission:
  goal: [12.2, -5.2, 0.9]
obstacles:
  - box: { min: [3, -7, 1.7], max: [3.5, 7, 1.91] }
  - box: { min: [4.9, -7, 1.7], max: [8.3, 7, 1.91] }
  - box: { min: [3.5, -7, 1.7], max: [4.9, -5.3, 1.91] }
  - box: { min: [3.5, -4.2, 1.7], max: [4.9, 1, 1.91] }
  - box: { min: [3.5, 2.4, 1.7], max: [4.9, 3, 1.91] }
  - box: { min: [3.5, 4.8, 1.7], max: [4.9, 7, 1.91] }
  - box: { min: [3, -7, 1.91], max: [3.1, 7, 4] }
  - box: { min: [8.2, -7, 0], max: [8.3, 7, 1.7] }
