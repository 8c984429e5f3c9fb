# expect: 8:66 obstacles[0].table.top
# a top thicker than the table is high
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
obstacles:
  - table: {center: [5, 0], size: [1.2, 0.8], height: 0.75, top: 0.8}
