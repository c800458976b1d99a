# A target crossing Q: one Gaussian (sigma 0.1) moving left to right at speed 0.05, 16 agents at
# order 2 (every point watched by its two nearest agents), tracked with the tracking law
# dP/dt = (I - dC/dP)^-1 (K (C_W - P) + dC_W/dt) (docs/mathematics.md, "Densities that move").
# The same target under the plain centroid law, which lags behind it:
# target_crossing_plain_order2.yaml.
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
  type: tracking
  gain: 2.0
  tracking_terms: 3     # Lee et al.'s (I - dC/dP)^-1 to 3 Neumann terms; 0 = the local law
integrator:
  method: rk4
  dt: 0.05
  t_end: 12
output:
  dir: out/target_crossing_order2
  every: 5
  png: true
