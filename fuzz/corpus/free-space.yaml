# Free space: the leader's path is the shortest six-direction path to the
# goal and the followers end on their slots.
format: triflock/1
name: free-space
arena:    { min: [-3, -3, 0], max: [15, 3, 3] }
swarm:    { count: 5, leader_start: [0, 0, 1.2] }
mission:  { goal: [10, 1.5, 1.6] }
