# expect: 8:50 obstacles[0].wall.widht
# a typo inside a shape
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
obstacles:
  - wall: {from: [6, -3], to: [6, 3], height: 2, widht: 0.1}
