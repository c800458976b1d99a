# Wheeled robots: 20 unicycles at order 2 in the unit square (on the office floor with its
# pillars: office_unicycles_order2.yaml), gradient law applied to a point 0.05 ahead of each wheel axis
# (docs/mathematics.md, "Agent dynamics"); speed at most 0.2, turn rate at most 2 rad per time
# unit, all starting with heading 0 (facing +x). trajectory.csv gains the heading theta.
region:
  polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]
order: 2
agents:
  random: {count: 20, seed: 3}
  dynamics: {type: unicycle, max_speed: 0.2, max_turn_rate: 2.0, lookahead: 0.05, headings: 0}
density:
  type: uniform
cost:
  type: sum_sq
controller:
  type: gradient
  gain: 5.0
integrator:
  method: rk4
  dt: 0.05
  t_end: 30
output:
  dir: out/unicycles_order2
  every: 2
  png: true
