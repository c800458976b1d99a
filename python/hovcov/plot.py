# SPDX-License-Identifier: GPL-3.0-or-later
"""matplotlib helpers for the paper's Fig. 4 panels: a partition, trajectories, the cost.

matplotlib is optional: it is imported when a helper is called. Each helper draws into the
given Axes and returns what it added, so a figure can be composed and styled as usual.
"""


def _mpl():
    try:
        import matplotlib.collections as collections
        import matplotlib.patches as patches
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError("hovcov.plot needs matplotlib (Debian: python3-matplotlib)") from e
    return collections, patches


def partition(ax, diagram, values=None, cmap="viridis", edgecolor="0.2", linewidth=0.6,
              sites=True, site_color="crimson", region=True, **kwargs):
    """Draws the cells of an OrderKDiagram (Fig. 4a/c).

    values: one number per cell (e.g. ``evaluation.cell_H`` or ``diagram.cell_areas``) to colour
    the cells with ``cmap``; None leaves them unfilled. Extra keyword arguments go to the
    collection. Returns the PolyCollection (a PatchCollection of the cells' pieces when Q is not
    convex; use it for a colour bar). Holes of Q are drawn filled.
    """
    collections, patches = _mpl()
    Q = diagram.region
    style = dict(edgecolors=edgecolor, linewidths=linewidth,
                 facecolors="none" if values is None else None, cmap=cmap, **kwargs)
    if Q.is_convex:
        paths = diagram.cell_polygons
        cells = collections.PolyCollection(paths, **style)
    else:  # a cell in pieces, with holes: one compound path per cell
        paths = [patches.PathPatch(_cell_path(pieces)) for pieces in diagram.cell_pieces]
        cells = collections.PatchCollection(paths, **style)
    if values is not None:
        if len(values) != len(paths):
            raise ValueError(f"partition: values has {len(values)} entries for {len(paths)} cells")
        cells.set_array(values)
    ax.add_collection(cells)
    if region:
        ax.add_patch(patches.Polygon(Q.outer, closed=True, fill=False, edgecolor="black", linewidth=1.2))
        for hole in Q.holes:  # obstacles drawn filled
            ax.add_patch(patches.Polygon(hole, closed=True, facecolor="0.55", edgecolor="black", linewidth=1.0))
    if sites:
        s = diagram.sites
        ax.plot(s[:, 0], s[:, 1], "o", color=site_color, markersize=3)
    v = Q.outer
    ax.set_xlim(v[:, 0].min(), v[:, 0].max())
    ax.set_ylim(v[:, 1].min(), v[:, 1].max())
    ax.set_aspect("equal")
    return cells


def _cell_path(pieces):
    from matplotlib.path import Path
    import numpy as np
    rings = [r for p in pieces for r in [p["outer"], *p["holes"]]]
    vertices = np.concatenate([np.vstack([r, r[:1]]) for r in rings])
    codes = np.concatenate([[Path.MOVETO] + [Path.LINETO] * (len(r) - 1) + [Path.CLOSEPOLY] for r in rings])
    return Path(vertices, codes)


def trajectories(ax, trajectory, start="o", end="s", color=None, linewidth=0.8, **kwargs):
    """Draws every agent's path of a Trajectory (or a (T, n, 2) array) (Fig. 4b).
    Returns the LineCollection."""
    collections, _ = _mpl()
    positions = getattr(trajectory, "positions", trajectory)
    if positions.ndim != 3 or positions.shape[2] != 2:
        raise ValueError(f"trajectories: expected positions of shape (T, n, 2), got {positions.shape}")
    paths = [positions[:, i, :] for i in range(positions.shape[1])]
    lines = collections.LineCollection(paths, colors=color or "tab:blue", linewidths=linewidth, **kwargs)
    ax.add_collection(lines)
    if start:
        ax.plot(positions[0, :, 0], positions[0, :, 1], start, color="0.4", markersize=3, fillstyle="none")
    if end:
        ax.plot(positions[-1, :, 0], positions[-1, :, 1], end, color="crimson", markersize=3)
    ax.autoscale_view()
    ax.set_aspect("equal")
    return lines


def cost(ax, trajectory, log=False, **kwargs):
    """Draws H(t) of a Trajectory (Fig. 4d). Returns the Line2D."""
    (line,) = ax.plot(trajectory.t, trajectory.H, **kwargs)
    ax.set_xlabel("t")
    ax.set_ylabel("H")
    if log:
        ax.set_yscale("log")
    return line
