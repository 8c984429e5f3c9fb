# expect: 7:26 faults.sensor_dropout
# a negative dropout probability
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
faults: {sensor_dropout: -0.5}
