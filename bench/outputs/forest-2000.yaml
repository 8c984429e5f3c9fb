# lattice-2000.yaml through a seeded forest of 600 pillars: less regular paths (avoidance, waits,
# boosts), so the positions compress less than in free space (bench/outputs/measure.sh)
format: triflock/1
name: forest-2000
sim: {dt: 0.02, max_time: 200}
arena: {min: [-60, -40, 0], max: [160, 40, 4]}
swarm: {count: 2000, leader_start: [0, 0, 1.2]}
mission: {goal: [150, 0, 1.2]}
obstacles:
  - forest: {count: 600, min: [-55, -38], max: [150, 38], size: 0.8, height: 4, seed: 7}
