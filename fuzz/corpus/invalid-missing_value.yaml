# expect: 6:3 sim.dt
# a key with no value
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
sim:
  dt:
  max_time: 10
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
