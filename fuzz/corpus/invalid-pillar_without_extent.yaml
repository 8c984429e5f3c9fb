# expect: 8:13 obstacles[0].pillar
# a pillar far beyond the arena, where its 0.2 m round away
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
obstacles:
  - pillar: {at: [1e18, 0], size: 0.2, height: 3}
