# A warehouse (metres, 30 x 20) with six racks, long thin holes 0.8 m deep and 10 m long: 24
# anchors localise tags by TDOA, where a point is served by its three nearest anchors and the fix
# is limited by the farthest of them (cost max, order 3, the paper's V). Anchors cannot stand in
# a rack, and a rack between two cells separates them.
region:
  polygon: [[0, 0], [30, 0], [30, 20], [0, 20]]
  holes:
    - [[5, 5], [5.8, 5], [5.8, 15], [5, 15]]
    - [[9, 5], [9.8, 5], [9.8, 15], [9, 15]]
    - [[13, 5], [13.8, 5], [13.8, 15], [13, 15]]
    - [[17, 5], [17.8, 5], [17.8, 15], [17, 15]]
    - [[21, 5], [21.8, 5], [21.8, 15], [21, 15]]
    - [[25, 5], [25.8, 5], [25.8, 15], [25, 15]]
order: 3
agents:
  random: {count: 24, seed: 2}
density:
  type: uniform
cost:
  type: max
controller:
  type: gradient
  gain: 0.02
integrator:
  method: euler
  dt: 0.5
  t_end: 5
output:
  dir: out/warehouse_tdoa_order3
  every: 1
  png: true
  frames: false
