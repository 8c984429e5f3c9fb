# expect: 9:25 swarm.formation[1].side
# two left followers of UAV 0
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm:
  count: 4
  formation:
    - {leader: 0, side: left}
    - {leader: 0, side: left}
    - {leader: 1, side: left}
mission: {goal: [12, 0, 1.2]}
