# expect: 6:17 mission.goal
# the goal beyond the far wall
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission: {goal: [20, 0, 1.2]}
