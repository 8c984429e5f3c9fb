# expect: 5:20 sensors.fov_deg
# a cone of 180 degrees
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
sensors: {fov_deg: 180}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
