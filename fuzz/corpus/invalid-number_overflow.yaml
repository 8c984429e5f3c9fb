# expect: 5:16 comms.range
# a number beyond double range
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
comms: {range: 1e999}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
