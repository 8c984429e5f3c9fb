# expect: 8:43 obstacles[0].forest.max
# a rectangle narrower than a pillar
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
obstacles:
  - forest: {count: 4, min: [2, -3], max: [2.1, 3], size: 0.2, height: 3}
