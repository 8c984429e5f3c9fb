# The baseline vasarhelyi (docs/baselines.md) pinned by the golden hashes: ten UAVs past two pillars
# to a goal, their beacons 40 ms late and 10 % lost (tools/golden.sh).
format: triflock/1
name: baseline-vasarhelyi
seed: 12
sim:      { max_time: 40 }
arena:    { min: [-5, -5, 0], max: [15, 5, 4] }
comms:    { latency: 0.04, loss: 0.1 }
swarm:    { count: 10, algorithm: vasarhelyi, leader_start: [0, 0, 1.5] }
mission:  { goal: [12, 0, 1.5] }
obstacles:
  - pillar: { at: [5, 0.6], size: 0.3, height: 4 }
  - pillar: { at: [8, -0.8], size: 0.3, height: 4 }
