# A ceiling over the whole width (its underside at 1.7 m, 0.3 m above the leader's cruise
# altitude), its lower level closed by a wall at its far end, one opening (y -0.4 .. 0.6) in the
# strip across it (x 7.9 .. 9.7) right on the leader's line; made by `triflock worlds --count 1000
# --seed 3 --uavs 3,5,15,100` (world 790). The leader sees the plate as it flies under it, and
# where its upward sensor goes quiet with the goal higher, it climbs through the opening
# (docs/algorithm.md §12, "An opening overhead"): over the plate at 18 s, all three at their goals
# at 46 s of 200. Before, it flew on under the opening to the far wall, and its map swept the
# plate: over it at 79 s, everyone at the goals at 105 s.
format: triflock/1
name: opening-overhead-3
seed: 136096
sim:      { max_time: 200 }
arena:    { min: [-2.4, -5, 0], max: [17.7, 5, 3.5] }
swarm:
  count: 3
  leader_start: [0, 0, 1.4]
mission:
  goal: [14.7, 2.9, 2.5]
  individual:
    - { uav: 2, goal: [16.8, 1.7, 1.7] }
obstacles:
  - box: { min: [3, -5, 1.7], max: [7.9, 5, 1.99] }
  - box: { min: [9.7, -5, 1.7], max: [10.8, 5, 1.99] }
  - box: { min: [7.9, -5, 1.7], max: [9.7, -0.4, 1.99] }
  - box: { min: [7.9, 0.6, 1.7], max: [9.7, 5, 1.99] }
  - box: { min: [3, -5, 1.99], max: [3.1, 5, 3.5] }
  - box: { min: [10.7, -5, 0], max: [10.8, 5, 1.7] }
