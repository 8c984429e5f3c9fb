# expect: 4:8 arena
# a number where a mapping belongs
format: triflock/1
arena: 5
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
