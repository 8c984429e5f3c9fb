# expect: 5:24 sensors.detect_uavs
# neither true nor false
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
sensors: {detect_uavs: maybe}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
