# A forest and five UAVs whose radio reaches 3 m, with position beacons; made by `triflock worlds
# --count 1000 --seed 3 --uavs 3,5,15,100` (world 71), the range and beacons added. UAV 2, climbing
# over a pillar, falls more than 3 m behind the team leader, which it follows: it deems it failed
# (docs/algorithm.md §6) and follows UAV 1, promoted in its plan, which is out of range too, and
# then moves up to UAV 0 again, never heard since. It used to hover where the link was lost, at
# x 3.7, to the end of the flight (4 of 5 at their goals); it now goes on to the slot it had, comes
# back into range and hears the dissolve: all five at their goals at 41 s of 200.
format: triflock/1
name: out-of-range-5
seed: 255003
sim:      { max_time: 200 }
comms:    { range: 3, beacon_hz: 10 }
arena:    { min: [-3.2, -5, 0], max: [20.7, 5, 3] }
swarm:
  count: 5
  leader_start: [0, 0, 1.4]
mission:
  goal: [17.7, 1.9, 2]
obstacles:
  - forest: { count: 30, min: [3, -5], max: [13, 5], size: 0.27, height: 3, seed: 937456 }
