# expect: 9:7 mission.waypoints[1]
# a waypoint inside a wall
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission:
  waypoints:
    - [3, 0, 1.2]
    - [6, 0, 1]
    - [12, 0, 1.2]
obstacles:
  - wall: {from: [6, -3], to: [6, 3], height: 2, thickness: 0.1}
