# expect: 7:24 faults.sensor_noise
# a quoted number is a string
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
faults: {sensor_noise: "0.01"}
