# SPDX-License-Identifier: GPL-3.0-or-later
"""hovcov.plot draws what it is given (matplotlib's Agg back end, no display)."""
import numpy as np
import pytest

import hovcov
import hovcov.plot
from conftest import random_sites

matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def test_partition_trajectories_cost(square, tmp_path):
    P = random_sites(15, 1)
    d = hovcov.OrderKDiagram(P, square, 2)
    r = hovcov.simulate(P, square, 2, t_end=1.0)
    fig, axes = plt.subplots(1, 3)
    cells = hovcov.plot.partition(axes[0], d, values=d.cell_areas)
    assert len(cells.get_paths()) == d.num_cells
    assert np.array_equal(cells.get_array(), d.cell_areas)
    lines = hovcov.plot.trajectories(axes[1], r)
    assert len(lines.get_segments()) == 15
    assert np.array_equal(lines.get_segments()[3], r.positions[:, 3, :])
    line = hovcov.plot.cost(axes[2], r, log=True)
    assert np.array_equal(line.get_ydata(), r.H)
    fig.savefig(tmp_path / "fig.png")
    assert (tmp_path / "fig.png").stat().st_size > 1000
    with pytest.raises(ValueError, match="values has 3 entries"):
        hovcov.plot.partition(axes[0], d, values=[1, 2, 3])
    with pytest.raises(ValueError, match="shape"):
        hovcov.plot.trajectories(axes[1], np.zeros((3, 2)))
    plt.close(fig)
