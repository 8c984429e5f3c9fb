# expect: 5:33 swarm.leader_start
# the leader is inside but its followers' slots are behind the arena's back face
format: triflock/1
arena: {min: [-1, -4, 0], max: [14, 4, 3]}
swarm: {count: 5, leader_start: [0, 0, 1.2]}
mission: {goal: [12, 0, 1.2]}
