# Noisy, unreliable range sensors: 1 cm standard deviation on every reading
# and 5% of readings missing, through a wall and a pillar forest.
format: triflock/1
name: noisy-sensors
seed: 9
sim:      { max_time: 180 }
arena:    { min: [-4, -5, 0], max: [18, 5, 3] }
swarm:    { count: 5, leader_start: [0, 0, 1.2] }
mission:  { goal: [15, 0, 1.2] }
faults:   { sensor_noise: 0.01, sensor_dropout: 0.05 }
obstacles:
  - wall:   { from: [5, -1.5], to: [5, 1.5], height: 2.2, thickness: 0.1 }
  - forest: { count: 15, min: [8, -3.5], max: [12, 3.5], size: 0.2, height: 3, seed: 3 }
