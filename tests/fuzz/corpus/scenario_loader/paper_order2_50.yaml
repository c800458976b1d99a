# The paper's simulation (Jiang, Sun, Anderson, "Higher order Voronoi based mobile coverage
# control", Fig. 4): 50 agents in the unit square, order-2 Voronoi partition, uniform density,
# sum of squared distances, gradient flow.
region:
  polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]
order: 2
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
  dir: out/paper_order2_50    # relative to the working directory
  every: 1
  png: true
  frames: false
