# expect: 4:14 arena.min
# two numbers where three belong
format: triflock/1
arena: {min: [-5, -5], max: [15, 5, 3]}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
