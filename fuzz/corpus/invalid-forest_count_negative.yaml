# expect: 8:21 obstacles[0].forest.count
# a negative number of pillars
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
obstacles:
  - forest: {count: -1, min: [2, -3], max: [10, 3], size: 0.2, height: 3}
