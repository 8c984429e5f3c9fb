# expect: 5:15 comms.loss
# a loss probability above 1
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
comms: {loss: 1.5}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
