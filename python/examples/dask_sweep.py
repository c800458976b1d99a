# SPDX-License-Identifier: GPL-3.0-or-later
"""A sweep over seeds and orders on a Dask cluster, and the final H against k.

Without arguments it starts a LocalCluster of two worker processes; pass a scheduler address
(e.g. tcp://10.0.0.5:8786) to use an existing cluster instead. Writes sweep_H_vs_k.png.
"""
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from distributed import Client, LocalCluster  # noqa: E402

import hovcov  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
scenario = hovcov.load_scenario(ROOT / "data/scenarios/paper_order2_50.yaml",
                                overrides={"agents.random.count": 20, "integrator.t_end": 10})
grid = {"agents.random.seed": range(6), "order": [1, 2, 3, 4]}

if __name__ == "__main__":
    if len(sys.argv) > 1:
        client = Client(sys.argv[1])
    else:
        client = Client(LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=None))
    with client:
        df = hovcov.sweep(scenario, grid, client=client)
    print(df.to_string(index=False))
    stats = df.groupby("order")["H_final"].agg(["mean", "std"])
    fig, ax = plt.subplots(figsize=(5, 4))
    ax.errorbar(stats.index, stats["mean"], yerr=stats["std"], marker="o", capsize=3)
    ax.set_xlabel("order k")
    ax.set_ylabel("final H (mean ± std over seeds)")
    fig.tight_layout()
    fig.savefig("sweep_H_vs_k.png", dpi=120)
    print("wrote sweep_H_vs_k.png")
