# expect: 5:18 comms.latency
# a negative latency
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
comms: {latency: -0.01}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
