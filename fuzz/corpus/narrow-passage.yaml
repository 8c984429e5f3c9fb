# A wall across the arena with one 0.7 m opening: narrower than the
# triangle, so the team goes through in single file with followers on
# distinct altitude layers. metrics.json reports the volume flow rate.
format: triflock/1
name: narrow-passage
arena:    { min: [-3, -4, 0], max: [21, 4, 3] }
swarm:    { count: 5, leader_start: [0, 0, 1.2] }
mission:  { goal: [18, 0, 1.2] }
obstacles:
  - box: { min: [6.0, -4.0, 0], max: [6.6, -0.35, 3] }
  - box: { min: [6.0,  0.35, 0], max: [6.6,  4.0, 3] }
