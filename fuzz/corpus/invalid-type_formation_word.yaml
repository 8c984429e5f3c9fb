# expect: 5:30 swarm.formation
# an unknown formation layout
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5, formation: triangle}
mission: {goal: [12, 0, 1.2]}
