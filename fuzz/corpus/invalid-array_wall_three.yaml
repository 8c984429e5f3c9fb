# expect: 8:18 obstacles[0].wall.from
# three numbers where two belong
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
obstacles:
  - wall: {from: [6, -3, 0], to: [6, 3], height: 2}
