# expect: 5:35 swarm.slot_tolerance
# a zero slot tolerance
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5, slot_tolerance: 0}
mission: {goal: [12, 0, 1.2]}
