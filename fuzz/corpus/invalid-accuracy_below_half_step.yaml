# expect: 5:32 planner.accuracy
# an unreachable accuracy
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
planner: {step: 0.2, accuracy: 0.05}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
