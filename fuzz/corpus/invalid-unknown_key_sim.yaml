# expect: 4:7 sim.dtt
# a typo in sim
format: triflock/1
sim: {dtt: 0.01}
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
