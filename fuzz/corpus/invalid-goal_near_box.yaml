# expect: 6:17 mission.goal
# the goal 5 cm above a box, closer than uav.radius
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission: {goal: [12, 0, 1.25]}
obstacles:
  - box: {min: [11, -1, 0], max: [13, 1, 1.2]}
