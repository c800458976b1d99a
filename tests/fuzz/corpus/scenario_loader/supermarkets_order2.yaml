# Supermarkets (the paper, V): each resident uses the nearer of their two nearest shops when the
# first is closed, so the service distance is the larger of the two: cost max, order 2, over a
# population raster of a few towns (data/densities/towns_64.pgm, synthetic; see its README).
region:
  polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]
order: 2
agents:
  random: {count: 20, seed: 8}
density:
  type: raster
  file: ../densities/towns_64.pgm     # relative to this file
  bounds: [[0, 0], [1, 1]]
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
  dir: out/supermarkets_order2
  every: 1
  png: true
  frames: false
