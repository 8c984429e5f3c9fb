# expect: 6:17 mission.goal
# the goal closer than uav.radius to the floor
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission: {goal: [12, 0, 0.05]}
