# expect: 10:13 faults.uav_failures[1].uav
# UAV 2 cannot fail twice
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
faults:
  uav_failures:
    - {uav: 2, at: 6.0}
    - {uav: 2, at: 8.0}
