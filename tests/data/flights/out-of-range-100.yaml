# Five walls with gaps across a 58 m arena and a hundred UAVs with position beacons; made by
# `triflock worlds --count 1000 --seed 3 --uavs 3,5,15,100` (world 669), the radio's 30 m range and
# beacons added. The team leader's second waypoint is 43 m on; a relay, UAV 21, still behind the
# second wall when its leader reaches its slot, is then more than 30 m from every UAV above it in
# the formation plan: it moves up the plan to the team leader, which it has never heard (out of
# range, not failed, docs/algorithm.md §6). It used to hover there to the end of the flight, and
# the 35 UAVs it leads with it (64 of 100 at their goals); it now goes on to the slot it had, comes
# back into range and hears the dissolve: all hundred reach their goals.
format: triflock/1
name: out-of-range-100
seed: 912725
sim:      { max_time: 480 }
comms:    { range: 30, beacon_hz: 10 }
arena:    { min: [-12.8, -8.5, 0], max: [45.8, 8.5, 3] }
swarm:
  count: 100
  leader_start: [0, 0, 1.5]
mission:
  waypoints:
    - [15, -1.7, 1.2]
    - [42.8, -0.4, 2.2]
  individual:
    - { uav: 53, goal: [43.8, -6.9, 0.9] }
obstacles:
  - wall: { from: [4.8, -8.5], to: [4.8, -4.4], height: 3, thickness: 0.28 }
  - wall: { from: [4.8, -2.9], to: [4.8, 0.3], height: 3, thickness: 0.28 }
  - wall: { from: [4.8, 1.9], to: [4.8, 8.5], height: 3, thickness: 0.28 }
  - wall: { from: [8.3, -8.5], to: [8.3, -4.4], height: 3, thickness: 0.17 }
  - wall: { from: [8.3, -1.7], to: [8.3, 2.8], height: 3, thickness: 0.17 }
  - wall: { from: [8.3, 5], to: [8.3, 8.5], height: 3, thickness: 0.17 }
  - wall: { from: [11.8, -8.5], to: [11.8, -4.4], height: 3, thickness: 0.26 }
  - wall: { from: [11.8, -2.1], to: [11.8, 8.5], height: 3, thickness: 0.26 }
  - wall: { from: [18.5, -8.5], to: [18.5, -7.7], height: 3, thickness: 0.19 }
  - wall: { from: [18.5, -5.2], to: [18.5, -2.9], height: 3, thickness: 0.19 }
  - wall: { from: [18.5, 0], to: [18.5, 2.8], height: 3, thickness: 0.19 }
  - wall: { from: [18.5, 4.2], to: [18.5, 8.5], height: 3, thickness: 0.19 }
  - wall: { from: [22.5, -8.5], to: [22.5, -8.1], height: 3, thickness: 0.19 }
  - wall: { from: [22.5, -6.1], to: [22.5, -1.7], height: 3, thickness: 0.19 }
  - wall: { from: [22.5, -0.2], to: [22.5, 4.7], height: 3, thickness: 0.19 }
  - wall: { from: [22.5, 6.3], to: [22.5, 8.5], height: 3, thickness: 0.19 }
  - wall: { from: [26.5, -8.5], to: [26.5, -7.9], height: 3, thickness: 0.2 }
  - wall: { from: [26.5, -6.8], to: [26.5, -3.2], height: 3, thickness: 0.2 }
  - wall: { from: [26.5, -0.6], to: [26.5, 2], height: 3, thickness: 0.2 }
  - wall: { from: [26.5, 4], to: [26.5, 8.5], height: 3, thickness: 0.2 }
