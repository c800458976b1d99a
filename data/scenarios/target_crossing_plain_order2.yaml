# The target of target_crossing_order2.yaml under the plain centroid law dp/dt = K (C_W - p),
# which sees only the density of the moment and lags behind the target by about its speed / K
# (docs/mathematics.md, "Densities that move"); compare cost.csv of the two runs.
region:
  polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]
order: 2
agents:
  random: {count: 16, seed: 23}
density:
  type: gaussian_mixture
  components:
    - {weight: 1.0, mean: [0.2, 0.5], cov: [[0.01, 0], [0, 0.01]], velocity: [0.05, 0]}
cost:
  type: sum_sq
controller:
  type: centroid
  gain: 2.0
integrator:
  method: rk4
  dt: 0.05
  t_end: 12
output:
  dir: out/target_crossing_plain_order2
  every: 5
  png: true
