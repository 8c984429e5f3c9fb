# A long wall closes the way from the arena's side face to a gap at its other
# end; after the team goal, the relay UAV 1 meets the wall on its way back to
# its held slot and starts following it toward the closed end. Test of the
# dissolved follower's turn after eight spacings (docs/algorithm.md section 5).
format: triflock/1
name: long-wall-relay
sim: { max_time: 600 }
arena: { min: [-5, -10, 0], max: [25, 10, 5] }
swarm:
  count: 9
  leader_start: [0, 0, 1.5]
  starts: [[0,0,1.5],[-2,3,1.0],[-2,-3,1.0],[-4,2,2.0],[-4,-2,2.0],[-3,0,3.0],[-1,5,1.2],[-1,-5,1.2],[-4.5,0,1.0]]
mission:
  waypoints: [[8, 4, 2.0], [16, -4, 1.5], [20, 0, 2.5]]
  individual:
    - { uav: 3, goal: [22, 6, 1.0] }
    - { uav: 5, goal: [10, -8, 4.0] }
    - { uav: 8, goal: [-3, 8, 0.5] }
obstacles:
  - wall: { from: [12, -10], to: [12, 6], height: 5, thickness: 0.2 }
  - box: { min: [4, -2, 0], max: [6, 2, 3] }
  - pillar: { at: [18, 2], size: 0.5, height: 5 }
