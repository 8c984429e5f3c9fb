# A ceiling over the whole width with its underside at 1.9 m, 0.8 m above the leader's cruise
# altitude (beyond the upward sensor's 0.5 m), its lower level closed by a wall at its far end
# (x 7.6), its openings in a strip across it (x 3.6 .. 5.5); made by `triflock worlds --count 200
# --seed 1 --uavs 3,5,15,100` (world 5). The leader meets the far wall with nothing overhead; it
# climbs first, sees the plate and sweeps under it (docs/algorithm.md §12, "Climbing first"): all
# three at their goals at about 100 s of 170. Sweeping the far wall at its cruise altitude first,
# the leader came through at 150 s and a follower never did.
format: triflock/1
name: high-plate-3
seed: 153126
sim:      { max_time: 170 }
arena:    { min: [-2.4, -6.5, 0], max: [14.6, 6.5, 3.5] }
swarm:
  count: 3
  leader_start: [0, 0, 1.1]
mission:
  goal: [11.6, -3.8, 1.5]
obstacles:
  - box: { min: [3, -6.5, 1.9], max: [3.6, 6.5, 2.1] }
  - box: { min: [5.5, -6.5, 1.9], max: [7.7, 6.5, 2.1] }
  - box: { min: [3.6, -6.5, 1.9], max: [5.5, -5.7, 2.1] }
  - box: { min: [3.6, -4.5, 1.9], max: [5.5, -1.5, 2.1] }
  - box: { min: [3.6, 0.4, 1.9], max: [5.5, 2.9, 2.1] }
  - box: { min: [3.6, 4.4, 1.9], max: [5.5, 6.5, 2.1] }
  - box: { min: [3, -6.5, 2.1], max: [3.1, 6.5, 3.5] }
  - box: { min: [7.6, -6.5, 0], max: [7.7, 6.5, 1.9] }
