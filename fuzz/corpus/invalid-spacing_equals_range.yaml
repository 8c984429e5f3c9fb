# expect: 6:28 swarm.spacing
# Definition 3: I_d must exceed S_d
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
sensors: {range: 0.5}
swarm: {count: 5, spacing: 0.5}
mission: {goal: [12, 0, 1.2]}
