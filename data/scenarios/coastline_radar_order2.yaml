# A stretch of sea (unit square scale) bounded by a coastline, with two islands: 16 bistatic radar
# pairs (order 2, cost -P_D as in bistatic_radar_order2.yaml) watch the water only. The coast is a
# non-convex outer ring and the islands are holes. The run is short: the radar's P_D is the
# slowest cost to integrate.
region:
  polygon: [[0, 0], [1, 0], [1, 0.55], [0.8, 0.7], [0.85, 1], [0.3, 1], [0.35, 0.8], [0.1, 0.75], [0, 0.5]]
  holes:
    - [[0.3, 0.3], [0.42, 0.28], [0.45, 0.4], [0.33, 0.42]]
    - [[0.65, 0.5], [0.75, 0.55], [0.62, 0.62]]
order: 2
agents:
  random: {count: 16, seed: 4}
density:
  type: uniform
cost:
  type: bistatic_radar
  K: 1.0e-3
  pfa: 1.0e-4
controller:
  type: gradient
  gain: 1.0
integrator:
  method: euler
  dt: 0.05
  t_end: 0.25
output:
  dir: out/coastline_radar_order2
  every: 1
  png: true
  frames: false
