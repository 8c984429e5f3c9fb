# Two slabs across the arena hung from its top (down to 1.7 m at x 4.3, to 2.4 m at x 7.8), a
# hundred UAVs with position beacons; made by `triflock worlds --count 1000 --seed 3 --uavs
# 3,5,15,100` (world 981), beacons added. After the dissolve UAV 93, leading a team of its own,
# comes to neighbours settled at their slots: its sensors see none of them, their beacons block
# its way ahead and the climb over it. The map's climb first (docs/algorithm.md §12, "Under a
# plate") is not asked for into a neighbour's way: asked for at every decision and turned back
# every time, UAV 93 hovered from 200 s to the end of the flight. Now all hundred reach their goals.
format: triflock/1
name: settled-neighbours-100
seed: 395408
sim:      { max_time: 360 }
comms:    { beacon_hz: 10 }
arena:    { min: [-12.8, -9, 0], max: [27.3, 9, 4] }
swarm:
  count: 100
  leader_start: [0, 0, 1.6]
mission:
  goal: [24.3, -0.9, 2.8]
  individual:
    - { uav: 5, goal: [26.3, 5.2, 1.8] }
    - { uav: 89, goal: [26.4, -2, 2.5] }
    - { uav: 93, goal: [25.9, 0, 2.2] }
obstacles:
  - box: { min: [4.32, -9, 1.7], max: [5.19, 9, 4] }
  - box: { min: [7.83, -9, 2.4], max: [8.68, 9, 4] }
