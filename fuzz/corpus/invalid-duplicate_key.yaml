# expect: 7:3 swarm.count
# the same key twice
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm:
  count: 5
  count: 6
mission: {goal: [12, 0, 1.2]}
