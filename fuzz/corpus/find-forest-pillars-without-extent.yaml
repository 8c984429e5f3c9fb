format: triflock/1
arena: {min: [-6,-6,0],max: [20,6,3]}
swarm: {count: 1}
mission: {goal: [6,0,1]}
obstacles:
- forest: {count: 61,min: [3,5],max: [12,9999999999999994],size: 2,height: 3}