# The paper's simulation (data/scenarios/paper_order2_50.yaml) with the anti-collocation term of
# its Section IV: u_i = g sum_{d_ij < r} (1 - d_ij/r)^2 (p_i - p_j)/d_ij (include/hovcov/control/
# controller.hpp), radius 0.05, gain 1. The minimum separation then stays above 0.9 r once the
# start's close pairs have separated.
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
  separation: {radius: 0.05, gain: 1.0}
integrator:
  method: rk4
  dt: 0.05
  t_end: 50
output:
  dir: out/separation_order2
  every: 1
  png: true
  frames: false
