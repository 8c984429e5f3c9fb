# expect: 4:32 arena.max
# zero height
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 0]}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
