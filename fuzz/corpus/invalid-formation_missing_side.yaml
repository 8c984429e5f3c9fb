# expect: 10:7 swarm.formation[2].side
# an entry without its side
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm:
  count: 4
  formation:
    - {leader: 0, side: left}
    - {leader: 0, side: right}
    - {leader: 1}
mission: {goal: [12, 0, 1.2]}
