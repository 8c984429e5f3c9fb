# expect: 4:10
# a Latin-1 byte in the name
format: triflock/1
name: café
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
