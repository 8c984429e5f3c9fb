# expect: 9:13 mission.individual[0].uav
# UAV 5 in a swarm of 5
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission:
  goal: [12, 0, 1.2]
  individual:
    - {uav: 5, goal: [12, 2, 1]}
