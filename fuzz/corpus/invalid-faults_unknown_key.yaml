# expect: 8:3 faults.sensor_drop
# a misspelt key in faults
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
faults:
  sensor_drop: 0.05
