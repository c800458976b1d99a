# Wheeled robots on the office floor (issue 23): 20 unicycles at order 2 in the L-shaped plan with
# five pillars of office_floor_order2.yaml (metres), the centroid law applied to a point 0.2 m
# ahead of each wheel axis (docs/mathematics.md, "Agent dynamics"); speed at most 0.5 m/s, turn
# rate at most 2 rad/s, all starting facing +x. A robot never enters a pillar or leaves the
# floor: a step that would meet a wall stops at the wall (a unicycle cannot slide sideways) with
# its heading kept, and it turns away on later steps. trajectory.csv gains the heading theta.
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
  dynamics: {type: unicycle, max_speed: 0.5, max_turn_rate: 2.0, lookahead: 0.2, headings: 0}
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
  t_end: 30
output:
  dir: out/office_unicycles_order2
  every: 5
  png: true
  frames: false
