# Redundancy against failures (issue 23): 18 agents cover the unit square at order 2; at t = 15,
# when they have settled, every third agent (6 of 18) fails and leaves; the 12 survivors go on.
# failures_order1.yaml is the same team at order 1. After the failure every point of an order-2
# team still has a survivor close by (its second-nearest agent was near), so the survivors'
# nearest-agent cost rises less: x1.96 at order 2 against x2.47 at order 1 (docs/scenario-reference.md,
# "Events"). agents.csv says who was present when.
region:
  polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]
order: 2
agents:
  random: {count: 18, seed: 6}
density:
  type: uniform
cost:
  type: sum_sq
controller:
  type: gradient
  gain: 5.0
integrator:
  method: rk4
  dt: 0.1
  t_end: 25
events:
  - {t: 15, leave: [0, 3, 6, 9, 12, 15]}
output:
  dir: out/failures_order2
  every: 1
  png: true
