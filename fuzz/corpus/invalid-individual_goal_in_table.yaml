# expect: 9:22 mission.individual[0].goal
# an individual goal inside a table leg
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission:
  goal: [12, 0, 1.2]
  individual:
    - {uav: 2, goal: [11.42, -0.38, 0.3]}
obstacles:
  - table: {center: [12, 0], size: [1.2, 0.8], height: 0.75}
