# expect: 5:14 uav.speed
# NaN
format: triflock/1
arena: {min: [-5, -5, 0], max: [15, 5, 3]}
uav: {speed: .nan}
swarm: {count: 5}
mission: {goal: [12, 0, 1.2]}
