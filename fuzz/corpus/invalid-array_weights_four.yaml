# expect: 5:20 planner.weights
# four weights
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
planner: {weights: [4, 2, 2, 1]}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
