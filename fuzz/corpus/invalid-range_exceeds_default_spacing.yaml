# expect: 5:18 sensors.range
# the range alone breaks Definition 3
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
sensors: {range: 1.2}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
