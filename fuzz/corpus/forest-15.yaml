# Fifteen UAVs (five lattice rows) through a seeded pillar forest.
format: triflock/1
name: forest-15
seed: 7
sim:      { max_time: 240 }
arena:    { min: [-6, -6, 0], max: [20, 6, 3] }
swarm:    { count: 15, leader_start: [0, 0, 1.2] }
mission:  { goal: [16, 0, 1.2] }
obstacles:
  - forest: { count: 40, min: [3, -4.5], max: [12, 4.5], size: 0.2, height: 3, seed: 4 }
