# SPDX-License-Identifier: GPL-3.0-or-later
"""Region(outer, holes=...): regions with obstacles in Python. The partition and evaluation equal
`hovcov-sim partition/evaluate --json` bit for bit (cells' pieces included), a simulation equals
`hovcov-sim run`'s trajectory.csv, shapely checks the cells independently (the pieces tile Q;
each cell is the brute-force k-set cell cut by Q), and broken rings raise naming the ring and
the vertex."""
import itertools
import json
import math
import pickle
import subprocess

import numpy as np
import pytest
import shapely.geometry as sg
import shapely.ops

import hovcov
from conftest import random_sites

HOLED = ["office_floor_order2", "coastline_radar_order2", "warehouse_tdoa_order3"]
SQUARE = [[0, 0], [1, 0], [1, 1], [0, 1]]
L_SHAPE = [[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]]
PILLARS = [[[0.3, 0.3], [0.5, 0.3], [0.5, 0.5], [0.3, 0.5]], [[1.4, 0.4], [1.7, 0.6], [1.4, 0.7]]]


def cli(exe, *args):
    return subprocess.run([exe, *map(str, args)], check=True, capture_output=True, text=True).stdout


def arrays_equal(rings, json_rings):
    return len(rings) == len(json_rings) and all(np.array_equal(np.array(j), r) for r, j in zip(rings, json_rings))


@pytest.mark.parametrize("name", HOLED)
def test_partition_and_evaluate_equal_cli_json(hovcov_sim, scenarios, name):
    path = scenarios / f"{name}.yaml"
    doc = json.loads(cli(hovcov_sim, "partition", path, "--json", "-"))
    s = hovcov.load_scenario(path)
    Q = s.region
    assert not Q.is_convex and len(Q.holes) == len(s.holes) > 0
    assert np.array_equal(np.array(doc["region"]["polygon"]), Q.outer)
    assert arrays_equal(Q.holes, doc["region"]["holes"])
    d = hovcov.OrderKDiagram(s.positions, Q, s.order)
    assert len(doc["cells"]) == d.num_cells
    pieces, areas, centroids, T = d.cell_pieces, d.cell_areas, d.cell_centroids, d.cell_sites
    for c, cell in enumerate(doc["cells"]):
        assert cell["sites"] == T[c].tolist()
        assert cell["area"] == areas[c] and cell["centroid"] == centroids[c].tolist()
        assert len(cell["pieces"]) == len(pieces[c])
        for mine, theirs in zip(pieces[c], cell["pieces"]):
            assert np.array_equal(np.array(theirs["outer"]), mine["outer"])
            assert arrays_equal(mine["holes"], theirs["holes"])
    assert doc["neighbors"] == [d.neighbors(i) for i in range(d.num_sites)]
    with pytest.raises(ValueError, match="use cell_pieces"):
        d.cell_polygons
    e = hovcov.evaluate(d, density=s.density, cost=s.cost)
    ev = json.loads(cli(hovcov_sim, "evaluate", path, "--json", "-"))
    assert ev["H"] == e.H
    assert [a["gradient"] for a in ev["agents"]] == e.gradient.tolist()
    assert [a["centroid_W"] for a in ev["agents"]] == e.centroid_W.tolist()


def test_simulate_in_office_equals_cli_trajectory(hovcov_sim, scenarios, tmp_path):
    path = scenarios / "office_floor_order2.yaml"
    cli(hovcov_sim, "run", path, "--out", tmp_path / "out", "--quiet", "--set", "output.png=false",
        "--set", "integrator.t_end=0.5")
    table = np.loadtxt(tmp_path / "out" / "trajectory.csv", delimiter=",", skiprows=1, ndmin=2)
    s = hovcov.load_scenario(path)
    r = hovcov.simulate(s.positions, s.region, s.order, controller="centroid", gain=1.0, dt=0.1, t_end=0.5)
    assert np.array_equal(table[:, 2:4].reshape(r.positions.shape), r.positions)
    assert np.all([s.region.contains(p).all() for p in r.positions])


def test_callbacks_in_a_region_with_holes_equal_the_library():
    """A Python law and a FunctionDensity give the library's bits over cut cells too."""
    Q = hovcov.Region(L_SHAPE, holes=PILLARS[:1])
    P = np.array([[0.2, 0.2], [1.5, 0.3], [0.3, 1.6], [0.9, 0.5], [0.6, 1.2], [1.8, 0.8], [0.7, 0.8]])
    gm = hovcov.GaussianMixture([1.0], [[0.6, 0.6]], [[[0.1, 0], [0, 0.1]]])
    d = hovcov.OrderKDiagram(P, Q, 2)
    a, b = hovcov.evaluate(d, gm), hovcov.evaluate(d, hovcov.FunctionDensity(gm))
    assert a.H == b.H and np.array_equal(a.gradient, b.gradient)
    builtin = hovcov.simulate(P, Q, 2, density=gm, t_end=0.2)
    mine = hovcov.simulate(P, Q, 2, density=hovcov.FunctionDensity(gm), t_end=0.2,
                           controller=lambda t, p, e: -1.0 * e.gradient)
    assert np.array_equal(builtin.positions, mine.positions)


def test_convex_region_is_as_before(square):
    assert square.is_convex and square.holes == [] and np.array_equal(square.vertices, square.hull)
    d = hovcov.OrderKDiagram(random_sites(12, 5), square, 2)
    # The convex cells as their one piece each.
    assert all(len(p) == 1 and np.array_equal(p[0]["outer"], poly) and p[0]["holes"] == []
               for p, poly in zip(d.cell_pieces, d.cell_polygons))
    # A non-convex outer ring is a region now (it was refused when Region was convex only).
    L = hovcov.Region(L_SHAPE)
    assert not L.is_convex and L.area == 3.0
    assert L.contains([[1.5, 1.5], [0.5, 1.5]]).tolist() == [False, True]


def test_pickle_keeps_holes():
    Q = hovcov.Region(L_SHAPE, holes=PILLARS)
    R = pickle.loads(pickle.dumps(Q))
    assert np.array_equal(R.outer, Q.outer) and arrays_equal(R.holes, [h.tolist() for h in Q.holes])
    assert R.area == Q.area


def shapely_region(Q):
    return sg.Polygon(Q.outer, [h for h in Q.holes])


def brute_force_cell(sites, T, box):
    """V(T) cut to `box`: the points closer to every site of T than to every site outside it,
    an intersection of half-planes {q : |q - p_a| <= |q - p_b|}, each clipped to the box."""
    cell = box
    far = 10 * (1 + np.abs(np.asarray(box.bounds)).max())
    for a in T:
        for b in set(range(len(sites))) - set(T):
            pa, pb = sites[a], sites[b]
            m, u = (pa + pb) / 2, (pa - pb) / np.linalg.norm(pa - pb)  # u points to pa's side
            w = np.array([-u[1], u[0]])
            half = sg.Polygon([m + far * w, m + far * w + far * u, m - far * w + far * u, m - far * w])
            cell = cell.intersection(half)
    return cell


@pytest.mark.parametrize("k", [1, 2, 3])
def test_cells_against_shapely_brute_force(k):
    Q = hovcov.Region(L_SHAPE, holes=PILLARS)
    region = shapely_region(Q)
    assert math.isclose(region.area, Q.area, rel_tol=1e-14)
    sites = random_sites(7, 26, 0, 2)  # a layout with cells in several pieces and holed cells
    d = hovcov.OrderKDiagram(sites, Q, k)
    assert any(len(p) > 1 or any(x["holes"] for x in p) for p in d.cell_pieces)
    # Every cell's pieces, as shapely polygons: valid, tiling Q.
    cells = [sg.MultiPolygon([sg.Polygon(p["outer"], p["holes"]) for p in pieces]) for pieces in d.cell_pieces]
    assert all(c.is_valid for c in cells)
    assert math.isclose(shapely.ops.unary_union(cells).area, Q.area, rel_tol=1e-12)
    assert math.isclose(sum(c.area for c in cells), Q.area, rel_tol=1e-12)
    # Each cell = the brute-force k-set cell cut by Q; every k-set with a cell of area is listed.
    box = sg.box(*region.bounds)
    listed = {tuple(t) for t in d.cell_sites}
    for T in itertools.combinations(range(7), k):
        expected = brute_force_cell(sites, T, box).intersection(region)
        if T in listed:
            c = d.cell_sites.tolist().index(list(T))
            assert math.isclose(d.cell_areas[c], expected.area, rel_tol=1e-9, abs_tol=1e-12)
            assert cells[c].symmetric_difference(expected).area <= 1e-9
        else:
            assert expected.area <= 1e-12


BROKEN = [
    (lambda: hovcov.Region([[0, 0], [1, 1], [1, 0], [0, 1]]), ValueError,
     "outer boundary: not simple: the edge from vertex 0"),
    (lambda: hovcov.Region(SQUARE, holes=[[[0.2, 0.2], [0.4, 0.2], [0.4, 0.4], [0.2, 0.4]],
                                          [[0.4, 0.3], [0.6, 0.3], [0.6, 0.5]]]), ValueError,
     "hole 1: not disjoint from the hole 0: its edge from vertex 0"),
    (lambda: hovcov.Region(SQUARE, holes=[[[1.2, 0.2], [1.4, 0.2], [1.4, 0.4]]]), ValueError,
     "hole 0: not inside the outer boundary (vertex 0"),
    (lambda: hovcov.Region(SQUARE, holes=[[[0, 0.2], [0.4, 0.2], [0.4, 0.4]]]), ValueError,
     "hole 0: not strictly inside the outer boundary: its edge from vertex 0"),
    (lambda: hovcov.Region(SQUARE, holes=[[[0.2, 0.2], [0.6, 0.2], [0.6, 0.6], [0.2, 0.6]],
                                          [[0.3, 0.3], [0.4, 0.3], [0.4, 0.4]]]), ValueError,
     "hole 1: lies inside the hole 0"),
    (lambda: hovcov.Region(SQUARE, holes=[[[0.2, 0.2], [0.4, math.nan], [0.4, 0.4]]]), ValueError,
     "Region: holes[0]: entry 3 (flat index) is nan"),
    (lambda: hovcov.Region([[0, 0], [1, math.inf], [1, 1]]), ValueError, "Region: polygon: entry 3"),
    (lambda: hovcov.Region(SQUARE, holes=[[[0.2, 0.2, 1], [0.4, 0.2, 1], [0.4, 0.4, 1]]]), ValueError,
     "Region: holes[0]: expected shape (n, 2), got (3, 3)"),
    (lambda: hovcov.Region(SQUARE, holes=[[0.2, 0.2], [0.4, 0.2], [0.4, 0.4]]), ValueError,
     "Region: holes[0]: expected shape (n, 2), got (2,)"),
    (lambda: hovcov.Region(SQUARE, holes=5), TypeError, "Region: holes: expected a list of (m, 2) rings"),
    (lambda: hovcov.Region(SQUARE, holes="ab"), TypeError, "Region: holes: expected a list"),
    (lambda: hovcov.Region(SQUARE, holes=[[[0.2, 0.2], [0.4, 0.2]]]), ValueError, "hole 0"),
    (lambda: hovcov.simulate([[0.35, 0.35], [0.8, 0.8], [0.1, 0.9]], hovcov.Region(SQUARE, holes=PILLARS[:1]), 2),
     ValueError, "initial agent 0"),
]


@pytest.mark.parametrize("index", range(len(BROKEN)))
def test_broken_region(index):
    call, error, message = BROKEN[index]
    with pytest.raises(error) as info:
        call()
    assert message in str(info.value)
