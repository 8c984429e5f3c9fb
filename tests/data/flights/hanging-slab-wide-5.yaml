# Five UAVs and two waypoints past a slab hanging from the arena's top down to 1.1 m across the
# whole width, then a partition (from `triflock worlds`, batch seed 1, world 76). The leader meets
# the slab at 1.4 m and finds it closed across the arena at that altitude; the planning map's
# probe (docs/algorithm.md §12, "Search") then tries over and under where it is, and it passes
# under. Before the probe the map tried the slab's face cell by cell, row by row, and the leader
# reached the second waypoint at 241 s, past max_time.
format: triflock/1
name: hanging-slab-wide-5
seed: 28652
sim:      { max_time: 220 }
arena:    { min: [-3.2, -5, 0], max: [22, 5, 4] }
swarm:
  count: 5
  leader_start: [0, 0, 1.4]
mission:
  waypoints:
    - [8, 1.8, 1.5]
    - [19, 1.2, 1.1]
obstacles:
  - box: { min: [4.69, -5, 1.1], max: [4.81, 5, 4] }
  - box: { min: [11.3, -5, 0], max: [12.5, 5, 2] }
