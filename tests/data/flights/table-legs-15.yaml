# Fifteen UAVs through a field of tables (from `triflock worlds`, batch seed 3, world 207). A
# follower catching up meets a table leg 6 cm thick across a cube diagonal of its cones: no cone
# sees it until the in-flight reflex turns the move back at the touch. Remembering only the
# direction turned back, it came back to the same place and touched the leg 316 times in 250 s;
# a move turned back twice at one place stays blocked there (docs/algorithm.md §12, "Reflex memory").
format: triflock/1
name: table-legs-15
seed: 843992
sim:      { max_time: 280 }
arena:    { min: [-5, -4, 0], max: [31.5, 4, 3.5] }
swarm:
  count: 15
  leader_start: [0, 0, 1.1]
mission:
  waypoints:
    - [10.7, 1.8, 1.6]
    - [28.5, 0.9, 1.6]
obstacles:
  - table: { center: [4.76, 1.13], size: [1, 2.1], height: 2, top: 0.06, leg: 0.06 }
  - table: { center: [5.66, 1.71], size: [2.1, 1.5], height: 1.9, top: 0.08, leg: 0.08 }
  - table: { center: [8.22, 3.05], size: [1.3, 0.9], height: 1, top: 0.1, leg: 0.08 }
  - table: { center: [5.8, 1.57], size: [1, 2.3], height: 2.2, top: 0.06, leg: 0.09 }
  - table: { center: [6.96, 1.11], size: [2.1, 0.8], height: 2.3, top: 0.09, leg: 0.06 }
  - table: { center: [17.11, -2.14], size: [0.9, 2.2], height: 0.8, top: 0.09, leg: 0.1 }
  - table: { center: [15.53, 1.05], size: [2.4, 1.8], height: 1.3, top: 0.06, leg: 0.09 }
  - table: { center: [19.94, 0.22], size: [2.1, 1.4], height: 1.4, top: 0.09, leg: 0.06 }
  - table: { center: [18.13, 0.66], size: [1.4, 0.8], height: 1.6, top: 0.05, leg: 0.06 }
  - table: { center: [16.87, 0.33], size: [1.9, 1.9], height: 0.9, top: 0.11, leg: 0.08 }
