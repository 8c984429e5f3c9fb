# expect: 4:7 name
# a list as the name
format: triflock/1
name: [a, b]
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
