# expect: 9:16 swarm.formation[1].leader
# UAVs 2 and 3 lead each other
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm:
  count: 4
  formation:
    - {leader: 0, side: left}
    - {leader: 3, side: left}
    - {leader: 2, side: right}
mission: {goal: [12, 0, 1.2]}
