# expect: 4:32 arena.max
# max below min on y
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, -6, 3]}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
