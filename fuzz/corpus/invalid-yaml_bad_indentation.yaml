# expect: 7:12
# a key indented under a scalar
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm:
  count: 5
    spacing: 1
mission: {goal: [12, 0, 1.2]}
