region: {polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]}
order: 2
agents: {random: {count: 12, seed: 3}}
controller: {type: centroid, gain: 1.0, mode: decentralised, neighbours: paper}
integrator: {method: rk4, dt: 0.05, t_end: 1, stall: {window: 20, rel_change: 1.0e-7}}
quadrature: {tolerance: 1.0e-9}
output: {dir: out, checkpoint: {every: 10, seconds: 2}}
