# expect: 8:3 algorithms.boids
# parameters for an algorithm that does not exist
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
algorithms:
  boids: { w_sep: 1 }
