# expect: 7:11 swarm.starts
# two starts for three UAVs
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm:
  count: 3
  starts: [[0, 0, 1], [-1, 1, 1]]
mission: {goal: [12, 0, 1.2]}
