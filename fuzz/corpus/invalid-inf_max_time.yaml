# expect: 4:17 sim.max_time
# infinity
format: triflock/1
sim: {max_time: .inf}
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
