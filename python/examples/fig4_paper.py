# SPDX-License-Identifier: GPL-3.0-or-later
"""The paper's Fig. 4 with matplotlib: 50 agents, order 2, uniform density, gradient flow.

(a) the initial order-2 partition, (b) the trajectories, (c) the final partition, (d) H(t).
Usage: python3 fig4_paper.py [SCENARIO.yaml] [OUT.png]   (default: data/scenarios/paper_order2_50.yaml)
"""
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import hovcov  # noqa: E402
import hovcov.plot  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
scenario = hovcov.load_scenario(sys.argv[1] if len(sys.argv) > 1 else ROOT / "data/scenarios/paper_order2_50.yaml")
out = sys.argv[2] if len(sys.argv) > 2 else "fig4.png"

r = hovcov.run(scenario)
initial = hovcov.OrderKDiagram(r.positions[0], scenario.region, scenario.order)
final = hovcov.OrderKDiagram(r.positions[-1], scenario.region, scenario.order)

fig, ax = plt.subplots(2, 2, figsize=(9, 9))
hovcov.plot.partition(ax[0, 0], initial)
ax[0, 0].set_title("(a) initial order-2 partition")
hovcov.plot.trajectories(ax[0, 1], r)
ax[0, 1].set_title("(b) trajectories")
hovcov.plot.partition(ax[1, 0], final)
ax[1, 0].set_title("(c) final partition")
hovcov.plot.cost(ax[1, 1], r)
ax[1, 1].set_title(f"(d) H: {r.H[0]:.5f} -> {r.H[-1]:.5f}")
fig.tight_layout()
fig.savefig(out, dpi=120)
print(f"wrote {out}: {r.steps} steps, H {r.H_initial:.6f} -> {r.H_final:.6f}")
