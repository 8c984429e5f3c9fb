# UAV 1 (a follower that leads the second triangle) fails at t = 6 s: it lands
# and stays as an obstacle; its followers 3 and 4 re-attach to UAV 0.
format: triflock/1
name: follower-failure
seed: 2
sim:      { max_time: 180 }
arena:    { min: [-3, -4, 0], max: [16, 4, 3] }
swarm:    { count: 5, leader_start: [0, 0, 1.2] }
mission:  { goal: [12, 0, 1.2] }
faults:
  uav_failures: [{ uav: 1, at: 6.0 }]
obstacles:
  - wall: { from: [8, -1.2], to: [8, 1.2], height: 2.2, thickness: 0.1 }
