# expect: 5:14 uav.boost
# a boost that slows followers down
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
uav: {boost: 0.5}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
