# expect: 9:8 swarm.formation[1].lead
# a typo inside a formation entry
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm:
  count: 3
  formation:
    - {leader: 0, side: left}
    - {lead: 0, side: right}
mission: {goal: [12, 0, 1.2]}
