# The same 50 agents as paper_order2_50.yaml at order 1: with sum_sq and a uniform density the
# gradient flow is Lloyd's centroidal Voronoi descent (docs/mathematics.md, "Useful checks").
region:
  polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]
order: 1
agents:
  random: {count: 50, seed: 20150701}
density:
  type: uniform
cost:
  type: sum_sq
controller:
  type: gradient
  gain: 1.0
integrator:
  method: rk4
  dt: 0.05
  t_end: 50
output:
  dir: out/lloyd_order1_50    # relative to the working directory
  every: 1
  png: true
  frames: false
