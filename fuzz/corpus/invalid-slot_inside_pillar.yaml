# expect: 5:33 swarm.leader_start
# a follower's slot inside a pillar
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 3, leader_start: [0, 0, 1.2]}
mission: {goal: [12, 0, 1.2]}
obstacles:
  - pillar: {at: [-0.866, 0.5], size: 0.2, height: 3}
