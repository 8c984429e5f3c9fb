# expect: 8:13 obstacles[0].pillar.size
# a pillar without size
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
obstacles:
  - pillar: {at: [3, 1], height: 3}
