# A 63-UAV triangular lattice (eleven rows) through clutter: boxes, a wall
# with gaps and scattered pillars.
format: triflock/1
name: lattice-63
seed: 3
sim:      { max_time: 480 }
arena:    { min: [-12, -9, 0], max: [42, 9, 3] }
swarm:    { count: 63, leader_start: [0, 0, 1.2] }
mission:  { goal: [36, 0, 1.2] }
obstacles:
  - box:    { min: [6, -2.0, 0], max: [7, 0.5, 1.8] }
  - wall:   { from: [14, -9], to: [14, -4], height: 3, thickness: 0.2 }
  - wall:   { from: [14, 4], to: [14, 9], height: 3, thickness: 0.2 }
  - forest: { count: 30, min: [17, -6], max: [24, 6], size: 0.2, height: 3, seed: 2 }
