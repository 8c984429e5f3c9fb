# Vásárhelyi et al. 2018's flock (docs/baselines.md) flying two laps of a walled 16 m square arena
# at its default parameters (robotsim's, scaled to the spacing and speed); compare the others with
#   triflock run examples/vasarhelyi-arena.yaml --set swarm.algorithm=reynolds
format: triflock/1
arena: {min: [-8, -8, 0], max: [8, 8, 4]}
sim: {max_time: 600}
swarm: {count: 10, algorithm: vasarhelyi, leader_start: [-2, -6, 2]}
mission:
  waypoints: [[6, -6, 2], [6, 6, 2], [-6, 6, 2], [-6, -6, 2], [6, -6, 2], [6, 6, 2], [-6, 6, 2], [-6, -6, 2]]
