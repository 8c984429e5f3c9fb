# expect: 5:33 swarm.leader_start
# the leader starts above the ceiling
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 1, leader_start: [0, 0, 3.5]}
mission: {goal: [12, 0, 1.2]}
