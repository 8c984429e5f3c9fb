# expect: 10:7 swarm.starts[2]
# an explicit start inside a box
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm:
  count: 3
  starts:
    - [0, 0, 1]
    - [-1, 1, 1]
    - [-1, -1, 1]
mission: {goal: [12, 0, 1.2]}
obstacles:
  - box: {min: [-2, -2, 0], max: [-0.5, -0.5, 2]}
