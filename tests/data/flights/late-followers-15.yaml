# Fifteen UAVs past two cups, with position beacons; made by `triflock worlds --count 1000 --seed 3
# --uavs 3,5,15,100` (world 13), the beacons added. The team goal is reached at 168 s and the
# formation dissolves with six UAVs still behind the first cup, 20 m from the slots they now hold.
# With planning memory a dissolved follower boosts to its held slot as it did to its moving one
# (docs/algorithm.md §5, "Mission end"): all fifteen at their goals at 255 s of 310. Flying there
# at cruise speed, one was still on its way at 310 s (14 of 15).
format: triflock/1
name: late-followers-15
seed: 426588
sim:      { max_time: 310 }
comms:    { beacon_hz: 10 }
arena:    { min: [-5, -6, 0], max: [27.2, 6, 3.5] }
swarm:
  count: 15
  leader_start: [0, 0, 1.6]
mission:
  waypoints:
    - [11.5, -1.1, 2.4]
    - [24.2, -0.2, 0.9]
  individual:
    - { uav: 1, goal: [26.4, 3.7, 0.7] }
    - { uav: 11, goal: [25.4, 3.2, 2.4] }
obstacles:
  - box: { min: [5.3, -0.6, 0], max: [5.4, 1.4, 3.5] }
  - box: { min: [3.6, 1.3, 0], max: [5.4, 1.4, 3.5] }
  - box: { min: [3.6, -0.6, 0], max: [5.4, -0.5, 3.5] }
  - box: { min: [17.5, -1.8, 0], max: [17.6, 1.8, 3.5] }
  - box: { min: [15.2, 1.7, 0], max: [17.6, 1.8, 3.5] }
  - box: { min: [15.2, -1.8, 0], max: [17.6, -1.7, 3.5] }
  - box: { min: [16.6, -3.9, 0], max: [16.7, -1.3, 2.8] }
  - box: { min: [13.8, -1.4, 0], max: [16.7, -1.3, 2.8] }
  - box: { min: [13.8, -3.9, 0], max: [16.7, -3.8, 2.8] }
