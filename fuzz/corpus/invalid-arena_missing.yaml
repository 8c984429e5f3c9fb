# expect: 3:1 arena
# no arena
format: triflock/1
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
