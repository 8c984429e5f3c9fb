# expect: 4:8 arena.max
# arena without max
format: triflock/1
arena: {min: [-5, -5, 0]}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
