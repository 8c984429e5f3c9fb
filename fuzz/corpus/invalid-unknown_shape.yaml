# expect: 9:5 obstacles[1].cylinder
# a shape that does not exist
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
obstacles:
  - box: {min: [4, -1, 0], max: [5, 1, 2]}
  - cylinder: {at: [3, 1], radius: 0.2}
