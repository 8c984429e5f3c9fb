# expect: 5:24 planner.weights[1]
# a zero weight
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
planner: {weights: [4, 0, 2]}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
