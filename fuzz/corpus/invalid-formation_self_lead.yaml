# expect: 8:16 swarm.formation[0].leader
# UAV 1 leads itself
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm:
  count: 4
  formation:
    - {leader: 1, side: left}
    - {leader: 0, side: right}
    - {leader: 1, side: left}
mission: {goal: [12, 0, 1.2]}
