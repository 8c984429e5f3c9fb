# expect: 9:16 mission.individual[0].target
# a typo in an individual goal
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission:
  goal: [12, 0, 1.2]
  individual:
    - {uav: 0, target: [12, 0, 0.3]}
