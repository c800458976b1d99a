# Bistatic radar (the paper, V.A): a point is watched by its two nearest agents (transmitter and
# receiver); f = -P_D with SNR lambda = K / (d_1^2 d_2^2) and false-alarm probability pfa, so H is
# minus the expected detected mass. With K = 1e-3 and pfa = 1e-4 (threshold -2 ln pfa = 18.4)
# P_D falls from 1 next to the agents to 0.5 at d_1 d_2 ~ 0.0073 (about 0.085 from both) and to
# pfa far away: over the unit square with 30 agents the detection probability varies visibly.
region:
  polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]
order: 2
agents:
  random: {count: 30, seed: 5}
density:
  type: uniform
cost:
  type: bistatic_radar
  K: 1.0e-3
  pfa: 1.0e-4
controller:
  type: gradient
  gain: 1.0
# The issue's accuracy is H to 1e-8 relative: at this tolerance the evaluation's true errors are
# about 1e-13 (H) and 1e-10 (gradient), against a 1e-13 evaluation (scripts/cost-tolerance.py),
# and a run takes about half the time it takes at the default 1e-10.
quadrature:
  tolerance: 1.0e-8
integrator:
  method: rk4
  dt: 0.05
  t_end: 30
output:
  dir: out/bistatic_radar_order2
  every: 1
  png: true
  frames: false
  figure:
    heat_map: cost  # the detection probability map P_D(q) under the cells
