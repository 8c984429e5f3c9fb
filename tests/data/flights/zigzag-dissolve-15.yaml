# Fifteen UAVs through a zigzag of walls and a channel, by two waypoints (from `triflock worlds`,
# batch seed 3, world 680). After the dissolve two followers' held slots lie behind the zigzag's
# walls, and the reactive rules, with the trail retraced once, swept the walls until max_time
# (13 of 15 at their goals). With planning memory a dissolved follower whose slot rules have not
# come nearer than ever for 200 decisions plans with a map of its own, as a leader does
# (docs/algorithm.md §12, "Dissolved followers"); all fifteen reach their goals (since the leader
# climbs first when stalled, §12 "Climbing first", without a follower's map).
format: triflock/1
name: zigzag-dissolve-15
seed: 24894
sim:      { max_time: 550 }
arena:    { min: [-5, -7, 0], max: [32.9, 7, 3] }
swarm:
  count: 15
  leader_start: [0, 0, 1.2]
mission:
  waypoints:
    - [12, 4.8, 1.6]
    - [29.9, 3.9, 1.5]
obstacles:
  - wall: { from: [4.3, -4.8], to: [4.3, 7], height: 3, thickness: 0.14 }
  - wall: { from: [6.8, -7], to: [6.8, 4.8], height: 3, thickness: 0.17 }
  - wall: { from: [9.3, -4.8], to: [9.3, 7], height: 3, thickness: 0.19 }
  - wall: { from: [13.5, -7], to: [13.5, -3.5], height: 3, thickness: 0.2 }
  - wall: { from: [13.5, -1.7], to: [13.5, 7], height: 3, thickness: 0.2 }
  - wall: { from: [13.5, -1.7], to: [23.4, -1.7], height: 3, thickness: 0.1 }
  - wall: { from: [13.5, -3.5], to: [23.4, -3.5], height: 3, thickness: 0.1 }
