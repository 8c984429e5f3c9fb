# expect: 4:7 seed
# a negative seed
format: triflock/1
seed: -3
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
