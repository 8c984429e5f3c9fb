# The paper's room with a bad radio: 30% of receptions lost and 0.2 s latency.
# Open loop, no acknowledgements: followers keep their last slot until a
# message gets through; the dissolve is repeated every second.
format: triflock/1
name: lossy-radio
seed: 5
sim:      { max_time: 180 }
arena:    { min: [-3, -3, 0], max: [15, 3, 3] }
comms:    { range: 30, latency: 0.2, loss: 0.3 }
swarm:    { count: 5, leader_start: [0, 0, 1.2] }
mission:
  goal: [12, 0, 1.2]
  individual:
    - { uav: 0, goal: [12, 0, 0.3] }
obstacles:
  - box:   { min: [5.5, -0.6, 0], max: [6.1, 0.5, 1.8] }
  - table: { center: [12, 0], size: [1.2, 0.8], height: 0.75, top: 0.05, leg: 0.05 }
