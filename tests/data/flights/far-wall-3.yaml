# A ceiling over the whole width, its underside at 1.8 m, 0.3 m above the leader's cruise
# altitude; its lower level closed by a wall at its far end (x 8.7), its openings in a strip
# across it (x 5.5 .. 7.4); made by `triflock worlds --count 1000 --seed 3 --uavs 3,5,15,100`
# (world 395). The leader meets the far wall under the plate: the map presumes that wall across
# the plate's width (docs/algorithm.md §12, "Under a plate") and sweeps the plate instead: all
# three at their goals at about 75 s of 170. Sweeping the far wall across the whole width first
# (13 m, 39 s along it), they were at their goals at 112 s.
format: triflock/1
name: far-wall-3
seed: 640629
sim:      { max_time: 170 }
arena:    { min: [-2.4, -7, 0], max: [15.7, 7, 3.5] }
swarm:
  count: 3
  leader_start: [0, 0, 1.5]
mission:
  goal: [12.7, -2.3, 1.1]
obstacles:
  - box: { min: [3, -7, 1.8], max: [5.5, 7, 1.97] }
  - box: { min: [7.4, -7, 1.8], max: [8.8, 7, 1.97] }
  - box: { min: [5.5, -7, 1.8], max: [7.4, -2.2, 1.97] }
  - box: { min: [5.5, -1, 1.8], max: [7.4, 3.4, 1.97] }
  - box: { min: [5.5, 4.7, 1.8], max: [7.4, 7, 1.97] }
  - box: { min: [3, -7, 1.97], max: [3.1, 7, 3.5] }
  - box: { min: [8.7, -7, 0], max: [8.8, 7, 1.8] }
