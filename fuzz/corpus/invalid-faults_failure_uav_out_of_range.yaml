# expect: 9:13 faults.uav_failures[0].uav
# a failure of a UAV the swarm does not have (count 5)
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
faults:
  uav_failures:
    - {uav: 5, at: 6.0}
