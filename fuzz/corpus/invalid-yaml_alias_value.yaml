# expect: 6:17
# an alias where a value belongs
format: triflock/1
arena: &box {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission: {goal: *box}
