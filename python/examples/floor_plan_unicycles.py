# SPDX-License-Identifier: GPL-3.0-or-later
"""Unicycles covering an L-shaped floor with pillars at order 2: the region with holes, its
cells' pieces, a run with the unicycle model, and a picture (hovcov.plot) if matplotlib is there.

    python3 floor_plan_unicycles.py [out.png]
"""
import sys

import numpy as np

import hovcov

floor = [[0, 0], [20, 0], [20, 12], [8, 12], [8, 6], [0, 6]]          # metres
pillars = [[[x - 0.3, y - 0.3], [x + 0.3, y - 0.3], [x + 0.3, y + 0.3], [x - 0.3, y + 0.3]]
           for x, y in [(4, 3), (12, 3), (16, 3), (12, 9), (16, 9)]]
Q = hovcov.Region(floor, holes=pillars)
rng = np.random.default_rng(1)
agents = rng.uniform([0, 0], [20, 12], size=(400, 2))
agents = agents[Q.contains(agents)][:12]

d = hovcov.OrderKDiagram(agents, Q, 2)
cut = sum(len(pieces) > 1 or any(p["holes"] for p in pieces) for pieces in d.cell_pieces)
print(d, f"|Q| = {Q.area}, cells in several pieces or holed: {cut}")

robots = hovcov.Unicycle(max_speed=0.5, max_turn_rate=1.5, lookahead=0.2, headings=0.0)
r = hovcov.simulate(agents, Q, 2, controller="centroid", dt=0.1, t_end=20.0, every=10, dynamics=robots)
print(f"H: {r.H[0]:.1f} -> {r.H[-1]:.1f}; headings at the end: {np.round(r.theta[-1], 2)}")
print("largest speed:", np.linalg.norm(r.velocities, axis=-1).max(), "<= 0.5")

if len(sys.argv) > 1:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import hovcov.plot
    fig, ax = plt.subplots(figsize=(8, 5))
    end = hovcov.OrderKDiagram(r.final_positions, Q, 2)
    hovcov.plot.partition(ax, end, values=end.cell_areas)
    hovcov.plot.trajectories(ax, r)
    fig.savefig(sys.argv[1], dpi=100)
