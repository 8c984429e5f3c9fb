# The team leader (UAV 0) fails at t = 6 s. Its lowest-id follower, UAV 1, is
# promoted and carries the mission on; UAV 2 follows the new leader.
format: triflock/1
name: leader-failure
seed: 3
sim:      { max_time: 180 }
arena:    { min: [-3, -4, 0], max: [16, 4, 3] }
swarm:    { count: 5, leader_start: [0, 0, 1.2] }
mission:  { goal: [12, 0, 1.2] }
faults:
  uav_failures: [{ uav: 0, at: 6.0 }]
obstacles:
  - box: { min: [8, -0.8, 0], max: [8.6, 0.8, 1.8] }
