# A hundred UAVs in one formation through a field of boxes (from `triflock worlds`,
# batch seed 1, world 10): followers crossing in the blind spots between the six cones touch
# without beacons; with `comms.beacon_hz` each UAV keeps clear of its neighbours' ways
# (docs/algorithm.md §12).
format: triflock/1
name: crowded-boxes-100
seed: 202717
sim:      { max_time: 380 }
arena:    { min: [-12.8, -9, 0], max: [43.3, 9, 3] }
swarm:
  count: 100
  leader_start: [0, 0, 1.6]
mission:
  goal: [40.3, -0.5, 1.8]
obstacles:
  - box: { min: [13.26, -5.44, 0], max: [13.76, -4.54, 2.1] }
  - box: { min: [3.52, 0.88, 0], max: [4.52, 2.78, 2.1] }
  - box: { min: [4.65, -5.68, 1.4], max: [5.25, -4.68, 2.8] }
  - box: { min: [3.74, 1.42, 0], max: [4.14, 2.32, 2.3] }
  - box: { min: [5.67, 3.25, 0], max: [7.37, 5.05, 1] }
  - box: { min: [7.57, -0.19, 0], max: [9.27, 0.31, 2.1] }
  - box: { min: [5.9, -8.52, 0.6], max: [6.9, -7.62, 1.6] }
  - box: { min: [4.53, 3.04, 0], max: [6.03, 4.04, 1.5] }
  - box: { min: [13.35, 2.19, 0], max: [13.75, 3.39, 2.4] }
  - box: { min: [6.32, 3.89, 0], max: [8.22, 5.09, 2.7] }
  - box: { min: [4.95, -2.53, 0], max: [5.75, -2.13, 2.8] }
  - box: { min: [3.95, -2.64, 1.6], max: [4.75, -1.24, 2.3] }
  - box: { min: [5, 4.62, 1.5], max: [5.8, 6.42, 2.9] }
  - box: { min: [10.95, 6.42, 0], max: [11.35, 7.32, 2] }
  - box: { min: [10.3, 5.86, 0], max: [11.1, 6.56, 2.8] }
  - box: { min: [9.83, -3.18, 1.9], max: [10.73, -2.18, 3] }
  - box: { min: [17.97, -1.21, 0], max: [18.67, 0.49, 0.9] }
  - box: { min: [21, -5.6, 0], max: [22.9, -4.4, 0.6] }
  - box: { min: [24.02, 5.39, 1.6], max: [25.92, 5.89, 2.7] }
  - box: { min: [18.71, 5.97, 0], max: [19.51, 7.17, 2.2] }
  - box: { min: [21.03, 2.68, 0.9], max: [22.23, 3.98, 1.9] }
  - box: { min: [17.86, -1.51, 0], max: [18.56, -1.11, 0.6] }
  - box: { min: [23.23, 4.02, 0], max: [24.63, 5.22, 1.6] }
  - box: { min: [22.19, 7.72, 0], max: [23.29, 8.32, 0.5] }
  - box: { min: [21.92, 7.83, 1.4], max: [23.02, 8.23, 2.5] }
  - box: { min: [17.89, -1.32, 1.1], max: [19.59, -0.92, 1.5] }
  - box: { min: [17.61, 4.7, 1], max: [19.11, 6.3, 1.4] }
  - box: { min: [21.04, -0.35, 1.3], max: [21.94, 1.15, 2.7] }
  - box: { min: [23.71, 3.01, 0], max: [25.31, 4.01, 0.9] }
  - box: { min: [22.17, 7.03, 1.4], max: [23.07, 8.83, 1.7] }
  - box: { min: [23.12, -0.51, 0], max: [24.32, 0.39, 2.1] }
