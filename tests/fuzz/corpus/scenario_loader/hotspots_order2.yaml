# Coverage of three hot spots: a Gaussian-mixture density with three components, 30 agents,
# order-2 partition, sum of squared distances (the paper's cost under a non-uniform phi).
region:
  polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]
order: 2
agents:
  random: {count: 30, seed: 11}
density:
  type: gaussian_mixture
  components:
    - {weight: 0.5, mean: [0.25, 0.7], cov: [[0.010, 0.004], [0.004, 0.015]]}
    - {weight: 0.3, mean: [0.7, 0.75], cov: [[0.008, 0.0], [0.0, 0.008]]}
    - {weight: 0.2, mean: [0.6, 0.25], cov: [[0.02, -0.006], [-0.006, 0.01]]}
cost:
  type: sum_sq
controller:
  type: gradient
  gain: 1.0
integrator:
  method: rk4
  dt: 0.05
  t_end: 30
output:
  dir: out/hotspots_order2
  every: 1
  png: true
  frames: false
