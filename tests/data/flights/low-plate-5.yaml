# A low ceiling over the whole width (its underside at 1.4 m, 0.1 m above the leader's cruise
# altitude), its lower level closed by a wall at its far end, its openings in a strip across it
# (x 5.6 .. 7.5) away from that wall; made by `triflock worlds --count 1000 --seed 3 --uavs
# 3,5,15,100` (world 53). Under the plate with the way ahead blocked, the planning map takes over
# at once and sweeps at the altitude from which the upward sensor sees the plate, up through an
# opening (docs/algorithm.md §12, "Under a plate"): all five at their goals at 156 s of 160.
# Waiting for the stall counts and flying the cells' centres, the leader never got there.
format: triflock/1
name: low-plate-5
seed: 896820
sim:      { max_time: 160 }
arena:    { min: [-3.2, -4.5, 0], max: [16.2, 4.5, 3.5] }
swarm:
  count: 5
  leader_start: [0, 0, 1.3]
mission:
  goal: [13.2, -0.7, 1.7]
obstacles:
  - box: { min: [3, -4.5, 1.4], max: [5.6, 4.5, 1.62] }
  - box: { min: [7.5, -4.5, 1.4], max: [8.5, 4.5, 1.62] }
  - box: { min: [5.6, -4.5, 1.4], max: [7.5, -3.5, 1.62] }
  - box: { min: [5.6, -1.8, 1.4], max: [7.5, -0.6, 1.62] }
  - box: { min: [5.6, 1.4, 1.4], max: [7.5, 4.5, 1.62] }
  - box: { min: [3, -4.5, 1.62], max: [3.1, 4.5, 3.5] }
  - box: { min: [8.4, -4.5, 0], max: [8.5, 4.5, 1.4] }
