# A plume that drifts and spreads, given as images with times (issue 23): three 48 x 48 frames
# (data/densities/plume_*.pgm, scripts/make_plume_pgms.py) at t = 0, 6, 12, phi linear in time
# between them. 14 agents at order 2 follow it with the tracking law, whose dC_W/dt integrates
# the exact dphi/dt (constant on each pixel between two frames) over the cells
# (docs/scenario-reference.md, "density.frames").
region:
  polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]
order: 2
agents:
  random: {count: 14, seed: 31}
density:
  type: raster_sequence
  frames:
    - t: 0
      file: ../densities/plume_0.pgm
    - t: 6
      file: ../densities/plume_1.pgm
    - t: 12
      file: ../densities/plume_2.pgm
  bounds: [[0, 0], [1, 1]]
cost:
  type: sum_sq
controller:
  type: tracking
  gain: 2.0
integrator:
  method: rk4
  dt: 0.05
  t_end: 12
output:
  dir: out/plume_raster_sequence_order2
  every: 5
  png: true
