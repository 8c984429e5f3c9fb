# expect: 4:30 swarm.algorithm
# an algorithm triflock does not fly
format: triflock/1
swarm: {count: 5, algorithm: boids}
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
mission: {goal: [12, 0, 1.2]}
