# expect: 7:24 faults.uav_failures
# a single failure still goes in a list
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
faults: {uav_failures: {uav: 2, at: 6}}
