# EPBHA "medium": a Pi-shaped partition open toward the swarm. Inside it
# several lateral sensors are active and the leader passes over the top.
format: triflock/1
name: partition-medium
arena:    { min: [-3, -4, 0], max: [15, 4, 3] }
swarm:    { count: 5, leader_start: [0, 0, 1.2] }
mission:  { goal: [12, 0, 1.2] }
obstacles:
  - box: { min: [6.0, -1.5, 0], max: [6.1, 1.5, 1.8] }     # back of the Pi
  - box: { min: [5.0,  1.4, 0], max: [6.1, 1.5, 1.8] }     # left wing
  - box: { min: [5.0, -1.5, 0], max: [6.1, -1.4, 1.8] }    # right wing
