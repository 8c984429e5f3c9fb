# Two ceilings one after the other, each with its upper level closed toward the swarm by a wall up
# to the arena's top; made by `triflock worlds --count 1000 --seed 3 --uavs 3,5,15,100` (world
# 170). Through the first ceiling's opening, the leader meets the second one's wall at the goal's
# altitude (2.6 m), above the second plate (underside 2.0 m). Its vertical probe (docs/algorithm.md
# §12, "The vertical probe") climbs to the arena's top, then goes the other way, down past the
# plate, and the leader flies in under it at 87 s; everyone at the goals at 133 s of 250. Climbing
# only, it swept the wall at the top: under the second plate at 130 s, all at 197 s.
format: triflock/1
name: entry-wall-climbed-3
seed: 670193
sim:      { max_time: 250 }
arena:    { min: [-2.4, -5, 0], max: [25, 5, 3.5] }
swarm:
  count: 3
  leader_start: [0, 0, 1.4]
mission:
  goal: [22, -1, 2.6]
  individual:
    - { uav: 1, goal: [23.4, -0.8, 0.8] }
    - { uav: 2, goal: [24.4, -4, 3] }
obstacles:
  - box: { min: [3, -5, 1.9], max: [3.9, 5, 2.12] }
  - box: { min: [5.8, -5, 1.9], max: [8, 5, 2.12] }
  - box: { min: [3.9, -5, 1.9], max: [5.8, -3.6, 2.12] }
  - box: { min: [3.9, -1.9, 1.9], max: [5.8, -1.2, 2.12] }
  - box: { min: [3.9, 0.6, 1.9], max: [5.8, 2, 2.12] }
  - box: { min: [3.9, 4, 1.9], max: [5.8, 5, 2.12] }
  - box: { min: [3, -5, 2.12], max: [3.1, 5, 3.5] }
  - box: { min: [7.9, -5, 0], max: [8, 5, 1.9] }
  - box: { min: [11, -5, 2], max: [15.1, 5, 2.17] }
  - box: { min: [16.8, -5, 2], max: [18.1, 5, 2.17] }
  - box: { min: [15.1, -5, 2], max: [16.8, -3.4, 2.17] }
  - box: { min: [15.1, -2.3, 2], max: [16.8, -1.2, 2.17] }
  - box: { min: [15.1, -0.1, 2], max: [16.8, 3.1, 2.17] }
  - box: { min: [15.1, 4.4, 2], max: [16.8, 5, 2.17] }
  - box: { min: [11, -5, 2.17], max: [11.1, 5, 3.5] }
  - box: { min: [18, -5, 0], max: [18.1, 5, 2] }
