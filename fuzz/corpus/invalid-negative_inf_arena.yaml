# expect: 4:15 arena.min[0]
# minus infinity in an array
format: triflock/1
arena: {min: [-.inf, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
