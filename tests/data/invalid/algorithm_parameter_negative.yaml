# expect: 8:36 algorithms.olfati-saber.d
# a lattice spacing below zero
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5, algorithm: olfati-saber}
mission: {goal: [12, 0, 1.2]}
algorithms:
  olfati-saber: { h_alpha: 0.2, d: -1 }
