# expect: 5:15 uav.radius
# a negative radius
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
uav: {radius: -0.1}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
