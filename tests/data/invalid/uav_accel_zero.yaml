# expect: 5:15 uav.accel
# a UAV that cannot accelerate
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
uav: { accel: 0 }
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
