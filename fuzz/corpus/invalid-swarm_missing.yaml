# expect: 3:1 swarm
# no swarm
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
mission: {goal: [12, 0, 1.2]}
