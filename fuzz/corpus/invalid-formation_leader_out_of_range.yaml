# expect: 10:16 swarm.formation[2].leader
# a leader that does not exist
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm:
  count: 4
  formation:
    - {leader: 0, side: left}
    - {leader: 0, side: right}
    - {leader: 7, side: left}
mission: {goal: [12, 0, 1.2]}
