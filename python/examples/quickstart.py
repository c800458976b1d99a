# SPDX-License-Identifier: GPL-3.0-or-later
"""The README's Python quick start: an order-2 diagram, its cost and gradient, a short run."""
import numpy as np

import hovcov

Q = hovcov.Region([[0, 0], [1, 0], [1, 1], [0, 1]])
sites = np.random.default_rng(7).random((20, 2))
d = hovcov.OrderKDiagram(sites, Q, 2)
print(d, "cells of agent 0:", d.cells_of(0), "N_0:", d.neighbors(0))
print("first cells:", d.cell_sites[:3].tolist(), "areas sum to", d.cell_areas.sum())

e = hovcov.evaluate(d, density=hovcov.Uniform(), cost=hovcov.SumSq())
print("H =", e.H, "|dH/dp| =", np.linalg.norm(e.gradient))

r = hovcov.simulate(sites, Q, 2, controller="gradient", t_end=5.0)
print("H:", r.H[0], "->", r.H[-1], "after", r.steps, "steps")
