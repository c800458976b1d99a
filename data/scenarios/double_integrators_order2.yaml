# Agents with inertia: 20 double integrators at order 2, u = -gain dH/dp - damping v, at most
# 0.5 in acceleration (docs/mathematics.md, "Agent dynamics"). Underdamped: H overshoots before
# it settles (gain H + kinetic energy does not rise while the limit is not reached).
# trajectory.csv gains the velocity vx,vy.
region:
  polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]
order: 2
agents:
  random: {count: 20, seed: 3}
  dynamics: {type: double_integrator, max_accel: 0.5, damping: 0.5}
density:
  type: uniform
cost:
  type: sum_sq
controller:
  type: gradient
  gain: 10.0
integrator:
  method: rk4
  dt: 0.05
  t_end: 30
output:
  dir: out/double_integrators_order2
  every: 2
  png: true
