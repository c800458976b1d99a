# Lloyd / CVT: the same 50 agents as paper_order2_50.yaml at order 1, moving to the centroids of
# their Voronoi cells (the centroid law, a continuous Lloyd iteration) until they stop: a
# centroidal Voronoi tessellation (docs/mathematics.md, "Useful checks"). Lloyd's flow crosses long
# plateaus of slow change, so it stops on either rule: every agent slower than `tolerance`, or H
# changed by less than 1e-7 of itself over 200 steps (t = 10); it stalls at t = 433 or so.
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
  type: centroid
  gain: 1.0
integrator:
  method: rk4
  dt: 0.05
  t_end: 1000
  tolerance: 1.0e-6
  stall: {window: 200, rel_change: 1.0e-7}
output:
  dir: out/lloyd_order1_50    # relative to the working directory
  every: 1
  png: true
  frames: false
