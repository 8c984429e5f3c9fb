# expect: 4:11 sim.dt
# a word where a number belongs
format: triflock/1
sim: {dt: fast}
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
