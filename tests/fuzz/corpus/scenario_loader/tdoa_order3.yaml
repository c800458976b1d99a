# TDOA localisation (the paper, V): a point is served by its three nearest sensors, and the
# quality of the fix is limited by the farthest of the three: cost max, order 3, 40 agents.
region:
  polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]
order: 3
agents:
  random: {count: 40, seed: 3}
density:
  type: uniform
cost:
  type: max
controller:
  type: gradient
  gain: 1.0
integrator:
  method: rk4
  dt: 0.05
  t_end: 30
output:
  dir: out/tdoa_order3
  every: 1
  png: true
  frames: false
