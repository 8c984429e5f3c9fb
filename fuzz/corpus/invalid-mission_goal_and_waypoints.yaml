# expect: 8:14 mission.waypoints
# both goal and waypoints
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission:
  goal: [12, 0, 1.2]
  waypoints: [[6, 0, 1.2], [12, 0, 1.2]]
