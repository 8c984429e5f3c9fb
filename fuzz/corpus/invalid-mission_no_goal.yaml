# expect: 6:10 mission
# a mission with neither goal nor waypoints
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission: {individual: [{uav: 1, goal: [12, 2, 1]}]}
