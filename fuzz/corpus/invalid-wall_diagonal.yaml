# expect: 8:31 obstacles[0].wall.to
# a wall that is not axis-aligned
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
obstacles:
  - wall: {from: [6, -3], to: [7, 3], height: 2}
