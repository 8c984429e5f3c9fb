# A ceiling over the whole width (2.1 .. 2.31 m), its lower level closed by a wall at its far end
# (x 10.4), its openings in a strip across it (x 7 .. 9); made by `triflock worlds --count 1000
# --seed 3 --uavs 3,5,15,100` (world 460). The leader and UAV 1 pass through an opening; UAV 2 is
# still under the plate when the leader reaches the team goal and the team dissolves. On its own,
# it meets the far wall: the map takes over at once, presumes that wall across the plate's width
# and looks for a way up (docs/algorithm.md §12, "Under a plate", which holds after the dissolve
# too): at its goal at about 147 s of 200, after some 33 s beside the wall. Without the rule after
# the dissolve it swept the wall to the end of the flight (76 s beside it, never at its goal).
format: triflock/1
name: dissolved-under-plate-3
seed: 978363
sim:      { max_time: 200 }
arena:    { min: [-2.4, -5.5, 0], max: [17.4, 5.5, 4] }
swarm:
  count: 3
  leader_start: [0, 0, 1]
mission:
  goal: [14.4, 2.2, 1.4]
  individual:
    - { uav: 2, goal: [15.7, 2.7, 1] }
obstacles:
  - box: { min: [3, -5.5, 2.1], max: [7, 5.5, 2.31] }
  - box: { min: [9, -5.5, 2.1], max: [10.5, 5.5, 2.31] }
  - box: { min: [7, -5.5, 2.1], max: [9, -2.7, 2.31] }
  - box: { min: [7, -1.5, 2.1], max: [9, 0, 2.31] }
  - box: { min: [7, 1.1, 2.1], max: [9, 1.7, 2.31] }
  - box: { min: [7, 3.2, 2.1], max: [9, 5.5, 2.31] }
  - box: { min: [3, -5.5, 2.31], max: [3.1, 5.5, 4] }
  - box: { min: [10.4, -5.5, 0], max: [10.5, 5.5, 2.1] }
