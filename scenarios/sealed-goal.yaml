# A goal sealed in a box (walls 0.2 m thick all round): no way in. The
# leader's reactive rules circle the box; its planning map records the faces
# it sees, and a search over the whole arena that finds no way twice (the
# marks forgotten in between) proves the goal unreachable: the UAV hovers,
# events.jsonl says goal_unreachable and the run ends long before max_time
# (docs/algorithm.md §12). Exit status 1: the mission failed.
format: triflock/1
name: sealed-goal
sim: { max_time: 600 }
arena: { min: [-2, -4, 0], max: [10, 4, 3] }
swarm:
  count: 1
  leader_start: [0, 0, 1.2]
mission:
  goal: [6, 0, 1.2]
obstacles:
  - box: { min: [5.2, -0.8, 0.4], max: [5.4, 0.8, 2.0] }
  - box: { min: [6.6, -0.8, 0.4], max: [6.8, 0.8, 2.0] }
  - box: { min: [5.2, -0.8, 0.4], max: [6.8, -0.6, 2.0] }
  - box: { min: [5.2, 0.6, 0.4], max: [6.8, 0.8, 2.0] }
  - box: { min: [5.2, -0.8, 0.4], max: [6.8, 0.8, 0.6] }
  - box: { min: [5.2, -0.8, 1.8], max: [6.8, 0.8, 2.0] }
