# Redundancy against failures, the order-1 reference: failures_order2.yaml at order 1 (ordinary
# Voronoi coverage). 18 agents, every third fails at t = 15; see failures_order2.yaml.
region:
  polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]
order: 1
agents:
  random: {count: 18, seed: 6}
density:
  type: uniform
cost:
  type: sum_sq
controller:
  type: gradient
  gain: 5.0
integrator:
  method: rk4
  dt: 0.1
  t_end: 25
events:
  - {t: 15, leave: [0, 3, 6, 9, 12, 15]}
output:
  dir: out/failures_order1
  every: 1
  png: true
