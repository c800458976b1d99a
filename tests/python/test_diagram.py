# SPDX-License-Identifier: GPL-3.0-or-later
"""OrderKDiagram against independent oracles: SciPy's Voronoi clipped to Q with shapely (order
1), and for small n every k-subset's cell built from half-planes with shapely (any order)."""
import itertools

import numpy as np
import pytest
import shapely.geometry as sg
from scipy.spatial import Voronoi

import hovcov
from conftest import random_sites

REGIONS = {
    "square": [[0, 0], [1, 0], [1, 1], [0, 1]],
    "hexagon": [[np.cos(a) + 2, np.sin(a) - 1] for a in np.linspace(0, 2 * np.pi, 7)[:-1]],
    "triangle": [[0, 0], [3, 0.5], [0.8, 2]],
}


def sites_in(region, n, seed):
    poly = sg.Polygon(region)
    x0, y0, x1, y1 = poly.bounds
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < n:
        q = rng.uniform([x0, y0], [x1, y1])
        if poly.contains(sg.Point(q)):
            out.append(q)
    return np.array(out)


def scipy_cells(sites, region):
    """Order-1 cells: SciPy's Voronoi of the sites plus four far points, clipped to Q."""
    Q = sg.Polygon(region)
    scale = 1e3 * (1 + np.abs(np.asarray(region)).max())
    far = np.array([[-scale, -scale], [scale, -scale], [scale, scale], [-scale, scale]])
    vor = Voronoi(np.vstack([sites, far]))
    cells = []
    for i in range(len(sites)):
        region_index = vor.point_region[i]
        ring = vor.regions[region_index]
        assert -1 not in ring
        cells.append(sg.Polygon(vor.vertices[ring]).convex_hull.intersection(Q))
    return cells


@pytest.mark.parametrize("name", sorted(REGIONS))
@pytest.mark.parametrize("n, seed", [(3, 1), (12, 2), (60, 3), (250, 4)])
def test_order_1_equals_scipy_voronoi_clipped(name, n, seed):
    region = REGIONS[name]
    sites = sites_in(region, n, seed)
    d = hovcov.OrderKDiagram(sites, hovcov.Region(region), 1)
    expected = scipy_cells(sites, region)
    scale = 1 + np.abs(np.asarray(region)).max()
    assert d.num_cells == n
    assert np.array_equal(d.cell_sites[:, 0], np.arange(n))
    for i, (poly, area, centroid, ref) in enumerate(
            zip(d.cell_polygons, d.cell_areas, d.cell_centroids, expected)):
        mine = sg.Polygon(poly)
        assert mine.is_valid and mine.exterior.is_ccw, i
        # Same point set: the symmetric difference is only rounding (corners within ~1e-15 scale).
        assert mine.symmetric_difference(ref).area <= 1e-12 * scale**2, i
        assert area == pytest.approx(ref.area, rel=1e-12, abs=1e-14 * scale**2)
        assert np.allclose(centroid, [ref.centroid.x, ref.centroid.y], rtol=0, atol=1e-12 * scale)
        # Every corner of the SciPy cell is a corner of ours (rounding apart), and vice versa.
        ref_corners = np.array(sg.polygon.orient(ref).exterior.coords)[:-1]
        dist = np.linalg.norm(ref_corners[:, None, :] - poly[None, :, :], axis=2)
        # SciPy/shapely keep corners closer than rounding or collinear ones; ours are cleaned.
        assert dist.min(axis=0).max() <= 1e-12 * scale, i


def halfplane_cell(sites, T, Q):
    """V(T) ∩ Q: points closer to every t in T than to every s outside T (shapely clipping)."""
    big = 1e3 * (1 + np.abs(np.array(Q.exterior.coords)).max())
    cell = Q
    for t in T:
        for s in range(len(sites)):
            if s in T:
                continue
            p, q = sites[t], sites[s]
            m, nrm = (p + q) / 2, (p - q) / np.linalg.norm(p - q)
            tang = np.array([-nrm[1], nrm[0]])
            half = sg.Polygon([m + big * tang, m + big * tang + big * nrm,
                               m - big * tang + big * nrm, m - big * tang])
            cell = cell.intersection(half)
            if cell.is_empty or cell.area == 0:
                return None
    return cell


@pytest.mark.parametrize("k", [1, 2, 3, 5])
@pytest.mark.parametrize("seed", [11, 12])
def test_order_k_equals_halfplane_oracle(k, seed):
    sites = random_sites(8, seed)
    Q = sg.Polygon(REGIONS["square"])
    d = hovcov.OrderKDiagram(sites, REGIONS["square"], k)
    expected = {}
    for T in itertools.combinations(range(8), k):
        cell = halfplane_cell(sites, T, Q)
        if cell is not None and cell.area > 1e-13:
            expected[T] = cell
    got = {tuple(row): i for i, row in enumerate(d.cell_sites)}
    assert set(got) == set(expected)
    for T, i in got.items():
        assert sg.Polygon(d.cell_polygons[i]).symmetric_difference(expected[T]).area <= 1e-12
        assert d.cell_areas[i] == pytest.approx(expected[T].area, rel=1e-11, abs=1e-14)


@pytest.mark.parametrize("k", [1, 2, 4])
def test_invariants_and_shapes(square, k):
    n = 40
    d = hovcov.OrderKDiagram(random_sites(n, 5), square, k)
    assert d.order == k and d.num_sites == n and len(d) == d.num_cells
    T = d.cell_sites
    assert T.dtype == np.int64 and T.shape == (d.num_cells, k)
    assert np.all(np.diff(T, axis=1) > 0)
    assert [tuple(r) for r in T] == sorted(tuple(r) for r in T)
    assert d.cell_areas.shape == (d.num_cells,) and d.cell_areas.dtype == np.float64
    assert d.cell_centroids.shape == (d.num_cells, 2)
    assert d.cell_areas.sum() == pytest.approx(1.0, rel=1e-12)
    assert d.area_W.shape == (n,) and d.area_W.sum() == pytest.approx(k, rel=1e-12)
    assert d.is_valid() and d.check() == []
    adjacency = d.adjacency
    for c, neighbours in enumerate(adjacency):
        assert neighbours == sorted(neighbours) and c not in neighbours
        assert all(c in adjacency[o] for o in neighbours)
    for i in range(n):
        cells = d.cells_of(i)
        assert cells == [c for c in range(d.num_cells) if i in T[c]]
        assert d.area_W[i] == pytest.approx(d.cell_areas[cells].sum(), rel=1e-14)
        # N_i: agents sharing a cell of P_i or in a cell adjacent to one (MATH.md).
        expected = set()
        for c in cells:
            for o in [c] + adjacency[c]:
                expected.update(T[o].tolist())
        expected.discard(i)
        assert d.neighbors(i) == sorted(expected)
    assert np.array_equal(d.sites, random_sites(n, 5))


def test_thread_counts_and_python_threads_give_the_same_bits(square):
    from concurrent.futures import ThreadPoolExecutor
    sites = random_sites(3000, 6)
    reference = hovcov.OrderKDiagram(sites, square, 3, threads=1)
    with ThreadPoolExecutor(4) as pool:
        diagrams = list(pool.map(lambda t: hovcov.OrderKDiagram(sites, square, 3, threads=t), [0, 1, 2, 0]))
    for d in diagrams:
        assert np.array_equal(d.cell_sites, reference.cell_sites)
        assert np.array_equal(d.cell_areas, reference.cell_areas)
        assert all(np.array_equal(a, b) for a, b in zip(d.cell_polygons, reference.cell_polygons))


def test_region(square):
    assert square.area == 1.0 and np.array_equal(square.centroid, [0.5, 0.5])
    cw = hovcov.Region([[0, 0], [0, 1], [1, 1], [1, 0]])
    assert sg.Polygon(cw.vertices).exterior.is_ccw
    assert list(square.contains([[0.5, 0.5], [2, 2], [1, 1]])) == [True, False, True]
    import pickle
    assert np.array_equal(pickle.loads(pickle.dumps(square)).vertices, square.vertices)
