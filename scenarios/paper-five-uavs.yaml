# The paper's Fig. 5 flight: five UAVs in two triangles sharing a vertex cross
# a room, pass a cabinet, reach the common goal above a table, and the leader
# then flies alone to its individual goal underneath the table. The paper's
# rules exactly: no planning memory (docs/algorithm.md §12).
format: triflock/1
name: paper-five-uavs
seed: 1
sim:      { dt: 0.02, max_time: 120 }
planner:  { memory_kib: 0 }
arena:    { min: [-3, -3, 0], max: [15, 3, 3] }
swarm:
  count: 5
  leader_start: [0, 0, 1.2]
  spacing: 1.0
  half_angle_deg: 30
mission:
  goal: [12, 0, 1.2]
  individual:
    - { uav: 0, goal: [12, 0, 0.3] }
obstacles:
  - box:   { min: [5.5, -0.6, 0], max: [6.1, 0.5, 1.8] }     # a cabinet in the way
  - table: { center: [12, 0], size: [1.2, 0.8], height: 0.75, top: 0.05, leg: 0.05 }
