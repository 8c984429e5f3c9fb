# expect: 8:5 obstacles[0]
# two shapes in one entry
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
obstacles:
  - box: {min: [4, -1, 0], max: [5, 1, 2]}
    pillar: {at: [3, 1], size: 0.2, height: 3}
