# expect: 10:5 faults.uav_failures[0]
# an empty list entry
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
faults:
  uav_failures:
    -
    - {uav: 1, at: 2}
