# expect: 5:8 swarm.count
# swarm without count
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {spacing: 1}
mission: {goal: [12, 0, 1.2]}
