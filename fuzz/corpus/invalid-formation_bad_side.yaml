# expect: 8:25 swarm.formation[0].side
# a side that is neither left nor right
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm:
  count: 4
  formation:
    - {leader: 0, side: up}
    - {leader: 0, side: right}
    - {leader: 1, side: left}
mission: {goal: [12, 0, 1.2]}
