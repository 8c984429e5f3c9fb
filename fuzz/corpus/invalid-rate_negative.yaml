# expect: 5:20 sensors.rate_hz
# a negative sensor rate
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
sensors: {rate_hz: -1}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
