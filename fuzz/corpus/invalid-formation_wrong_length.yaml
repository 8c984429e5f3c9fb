# expect: 7:14 swarm.formation
# two entries for a swarm of four
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm:
  count: 4
  formation: [{leader: 0, side: left}, {leader: 0, side: right}]
mission: {goal: [12, 0, 1.2]}
