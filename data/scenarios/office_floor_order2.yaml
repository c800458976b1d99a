# An office floor (metres): an L-shaped plan with five pillars, covered by 20 agents (e.g. Wi-Fi
# relays) at order 2, so that every point keeps a second relay when the nearest fails. The
# pillars are holes of the region: cells are clipped around them and agents slide along them.
region:
  polygon: [[0, 0], [20, 0], [20, 12], [8, 12], [8, 6], [0, 6]]
  holes:
    - [[3.7, 2.7], [4.3, 2.7], [4.3, 3.3], [3.7, 3.3]]
    - [[11.7, 2.7], [12.3, 2.7], [12.3, 3.3], [11.7, 3.3]]
    - [[15.7, 2.7], [16.3, 2.7], [16.3, 3.3], [15.7, 3.3]]
    - [[11.7, 8.7], [12.3, 8.7], [12.3, 9.3], [11.7, 9.3]]
    - [[15.7, 8.7], [16.3, 8.7], [16.3, 9.3], [15.7, 9.3]]
order: 2
agents:
  random: {count: 20, seed: 1}
density:
  type: uniform
cost:
  type: sum_sq
controller:
  type: centroid
  gain: 1.0
integrator:
  method: rk4
  dt: 0.1
  t_end: 5
output:
  dir: out/office_floor_order2
  every: 1
  png: true
  frames: false
