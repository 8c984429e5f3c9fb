# 2,000 UAVs in the lattice layout through free space for the whole 200 s (the goal is 150 m away
# at 0.5 m/s: the run ends at max_time, exit 1): the output sizes and speeds of
# docs/report-data.md, "Sizes and speed" (bench/outputs/measure.sh)
format: triflock/1
name: lattice-2000
sim: {dt: 0.02, max_time: 200}
arena: {min: [-60, -40, 0], max: [160, 40, 4]}
swarm: {count: 2000, leader_start: [0, 0, 1.2]}
mission: {goal: [150, 0, 1.2]}
