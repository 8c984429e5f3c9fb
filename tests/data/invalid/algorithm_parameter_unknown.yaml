# expect: 8:17 algorithms.vasarhelyi.p_repulse
# a parameter the algorithm does not have
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5, algorithm: vasarhelyi}
mission: {goal: [12, 0, 1.2]}
algorithms:
  vasarhelyi: { p_repulse: 0.4 }
