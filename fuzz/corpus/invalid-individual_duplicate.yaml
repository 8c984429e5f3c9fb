# expect: 10:13 mission.individual[1].uav
# two goals for UAV 1
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission:
  goal: [12, 0, 1.2]
  individual:
    - {uav: 1, goal: [12, 2, 1]}
    - {uav: 1, goal: [12, -2, 1]}
