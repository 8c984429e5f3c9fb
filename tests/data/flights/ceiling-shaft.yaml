# A vertical shaft: the goal is straight above the start, under two ceilings
# whose openings are offset in x (x > 1 at z = 10, x < -1 at z = 18). The YZ
# search holds x, so it cannot find them; the XZ fallback does
# (docs/algorithm.md section 4).
format: triflock/1
name: ceiling-shaft
sim: { max_time: 900 }
arena: { min: [-4, -4, 0], max: [4, 4, 30] }
swarm:
  count: 5
  leader_start: [0, 0, 1.2]
mission:
  goal: [0, 0, 26]
obstacles:
  - box: { min: [-4, -4, 10], max: [1, 4, 10.3] }
  - box: { min: [-1, -4, 18], max: [4, 4, 18.3] }
