# EPBHA "hard": a box open on one side (toward the swarm) with a lid. Inside,
# lateral sensors and the top sensor are active: the leader backs out
# diagonally, then follows the box round to the goal.
format: triflock/1
name: box-hard
arena:    { min: [-3, -4, 0], max: [15, 4, 3] }
swarm:    { count: 5, leader_start: [0, 0, 1.2] }
mission:  { goal: [12, 0, 1.2] }
obstacles:
  - box: { min: [6.0, -1.0, 0],   max: [6.1,  1.0, 1.6] }   # back
  - box: { min: [4.5,  0.9, 0],   max: [6.1,  1.0, 1.6] }   # left side
  - box: { min: [4.5, -1.0, 0],   max: [6.1, -0.9, 1.6] }   # right side
  - box: { min: [4.5, -1.0, 1.5], max: [6.1,  1.0, 1.6] }   # lid
