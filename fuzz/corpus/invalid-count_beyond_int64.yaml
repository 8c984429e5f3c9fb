# expect: 5:16 swarm.count
# an integer beyond 64 bits
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 99999999999999999999999}
mission: {goal: [12, 0, 1.2]}
