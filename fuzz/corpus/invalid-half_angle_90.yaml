# expect: 5:35 swarm.half_angle_deg
# a flat triangle
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5, half_angle_deg: 90}
mission: {goal: [12, 0, 1.2]}
