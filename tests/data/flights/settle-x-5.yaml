# Five UAVs through two channels and a zigzag of walls to individual goals (from `triflock worlds`,
# batch seed 1, world 63). After the dissolve UAV 1 began its YZ search a step short of its goal's
# x, while UAV 0 stood in the way along x; when UAV 0 moved on, the YZ search, done, held x and
# UAV 1 hovered 0.1 m from its goal until max_time. With memory a fixed goal's finished YZ search
# goes back to settle x (docs/algorithm.md §3, "Settling x"). (Memoryless, UAV 1 never passes the
# walls.)
format: triflock/1
name: settle-x-5
seed: 332235
sim:      { max_time: 500 }
arena:    { min: [-3.2, -5, 0], max: [26.1, 5, 3] }
swarm:
  count: 5
  leader_start: [0, 0, 1.1]
  starts:
    - [0, 0, 1.1]
    - [-0.8, -2.2, 0.8]
    - [-1.2, 3, 0.8]
    - [-0.9, 2.1, 1.5]
    - [-0.8, 3.9, 0.7]
mission:
  waypoints:
    - [8.9, 0.1, 1.2]
    - [23.1, -1.5, 2]
  individual:
    - { uav: 0, goal: [25.5, 2.3, 1.2] }
    - { uav: 1, goal: [25.4, 2.3, 0.5] }
    - { uav: 4, goal: [24.3, -1.7, 0.6] }
obstacles:
  - wall: { from: [4.1, -3.1], to: [4.1, 5], height: 3, thickness: 0.1 }
  - wall: { from: [6.3, -5], to: [6.3, 3.1], height: 3, thickness: 0.1 }
  - wall: { from: [11.4, -3.2], to: [11.4, 5], height: 3, thickness: 0.2 }
  - wall: { from: [13.4, -5], to: [13.4, 3.2], height: 3, thickness: 0.12 }
  - wall: { from: [15.4, -3.2], to: [15.4, 5], height: 3, thickness: 0.12 }
  - wall: { from: [17.4, -5], to: [17.4, 3.2], height: 3, thickness: 0.14 }
