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


def test_partition_of_a_region_with_holes(tmp_path):
    """The cells of a holed region as compound paths (every piece and hole), obstacles filled."""
    Q = hovcov.Region([[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]],
                      holes=[[[0.3, 0.3], [0.5, 0.3], [0.5, 0.5], [0.3, 0.5]]])
    d = hovcov.OrderKDiagram(random_sites(9, 2, 0, 1), Q, 2)
    fig, ax = plt.subplots()
    cells = hovcov.plot.partition(ax, d, values=d.cell_areas)
    paths = cells.get_paths()
    assert len(paths) == d.num_cells
    rings = [1 + len(p["holes"]) for pieces in d.cell_pieces for p in pieces]
    from matplotlib.path import Path
    assert sum(int((p.codes == Path.MOVETO).sum()) for p in paths) == sum(rings)
    assert len(ax.patches) == 2  # the outer ring and the filled hole
    fig.savefig(tmp_path / "holes.png")
    plt.close(fig)
