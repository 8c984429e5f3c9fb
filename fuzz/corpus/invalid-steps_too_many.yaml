# expect: 4:28 sim.max_time
# 1e10 steps
format: triflock/1
sim: {dt: 0.001, max_time: 1e7}
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
