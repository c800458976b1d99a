# SPDX-License-Identifier: GPL-3.0-or-later
"""Broken input on every argument path: ValueError (TypeError for a wrong type) with the
library's message naming the argument; never a crash, never a half-made result."""
import math
import pickle

import numpy as np
import pytest

import hovcov
from conftest import random_sites

SQUARE = [[0, 0], [1, 0], [1, 1], [0, 1]]
P = random_sites(6, 1)


def good_diagram():
    return hovcov.OrderKDiagram(P, SQUARE, 2)


CASES = [
    # (callable, exception, message fragment)
    (lambda: hovcov.Region([[0, 0], [1, 1], [1, 0], [0, 1]]), ValueError, "outer boundary: not simple"),
    (lambda: hovcov.Region([[0, 0], [1, 0]]), ValueError, ""),
    (lambda: hovcov.Region([[0, 0, 0], [1, 0, 0], [1, 1, 1]]), ValueError, "expected shape (n, 2), got (3, 3)"),
    (lambda: hovcov.Region([[0, 0], [1, math.nan], [1, 1]]), ValueError, "finite"),
    (lambda: hovcov.Region("square"), TypeError, "got a string"),
    (lambda: hovcov.Region([["a", "b"], ["c", "d"], ["e", "f"]]), TypeError, "dtype"),
    (lambda: hovcov.Region(None), TypeError, "None"),
    (lambda: hovcov.Region(SQUARE, holes=[[[0, 0.2], [0.3, 0.2], [0.3, 0.3]]]), ValueError, "hole 0: not strictly inside"),
    (lambda: hovcov.OrderKDiagram(P, SQUARE, 6), ValueError, "order k = 6 is out of range"),
    (lambda: hovcov.OrderKDiagram(P, SQUARE, 0), ValueError, "out of range"),
    (lambda: hovcov.OrderKDiagram(P, SQUARE, 2.0), TypeError, "k: expected an int, got float"),
    (lambda: hovcov.OrderKDiagram(P, SQUARE, True), TypeError, "k: expected an int"),
    (lambda: hovcov.OrderKDiagram(P[:1], SQUARE, 1), ValueError, ""),
    (lambda: hovcov.OrderKDiagram(P.T, SQUARE, 1), ValueError, "sites: expected shape (n, 2), got (2, 6)"),
    (lambda: hovcov.OrderKDiagram(P.ravel(), SQUARE, 1), ValueError, "sites: expected shape (n, 2), got (12,)"),
    (lambda: hovcov.OrderKDiagram(np.where(P > 0.9, np.inf, P), SQUARE, 1), ValueError, "sites: entry"),
    (lambda: hovcov.OrderKDiagram(P + 1j, SQUARE, 1), TypeError, "dtype"),
    (lambda: hovcov.OrderKDiagram(P, SQUARE, 1, threads=-1), ValueError, "threads"),
    (lambda: hovcov.OrderKDiagram(P, "Q", 1), TypeError, "region"),
    (lambda: good_diagram().neighbors(6), ValueError, "agent 6 is out of range 0..5"),
    (lambda: good_diagram().cells_of(-1), ValueError, "agent -1 is out of range"),
    (lambda: good_diagram().cells_of(1.5), TypeError, "agent: expected an int"),
    (lambda: hovcov.evaluate("d"), TypeError, "diagram must be an OrderKDiagram"),
    (lambda: hovcov.evaluate(good_diagram(), density="uniform"), TypeError, "density must be"),
    (lambda: hovcov.evaluate(good_diagram(), cost="sum_sq"), TypeError, "cost must be"),
    (lambda: hovcov.evaluate(hovcov.OrderKDiagram(P, SQUARE, 3), cost=hovcov.BistaticRadar()), ValueError, "k"),
    (lambda: hovcov.evaluate(good_diagram(), rel_tol=-1), ValueError, "rel_tol"),
    (lambda: hovcov.evaluate(good_diagram(), rel_tol=math.nan), ValueError, "rel_tol"),
    (lambda: hovcov.PNorm(0.5), ValueError, "cost 'pnorm': p = 0.500000 must be finite and >= 1"),
    (lambda: hovcov.PNorm("3"), TypeError, "PNorm: p: expected a number"),
    (lambda: hovcov.BistaticRadar(K=-1), ValueError, "K"),
    (lambda: hovcov.BistaticRadar(pfa=1.5), ValueError, "pfa"),
    (lambda: hovcov.GaussianMixture([1], [[0, 0]], [[[1, 2], [3, 1]]]), ValueError, "symmetric"),
    (lambda: hovcov.GaussianMixture([1], [[0, 0]], [[[-1, 0], [0, 1]]]), ValueError, "positive definite"),
    (lambda: hovcov.GaussianMixture([-1], [[0, 0]], [[[1, 0], [0, 1]]]), ValueError, "weight"),
    (lambda: hovcov.GaussianMixture([1, 1], [[0, 0]], [[[1, 0], [0, 1]]]), ValueError, "same length"),
    (lambda: hovcov.GaussianMixture([1], [[0, 0]], [[1, 0], [0, 1]]), ValueError, "covs: expected shape (c, 2, 2)"),
    (lambda: hovcov.Raster(np.zeros((3, 4)), [[0, 0], [1, 1]]), ValueError, "zero"),
    (lambda: hovcov.Raster(-np.ones((3, 4)), [[0, 0], [1, 1]]), ValueError, "is not a finite value >= 0"),
    (lambda: hovcov.Raster(np.ones(4), [[0, 0], [1, 1]]), ValueError, "2-D"),
    (lambda: hovcov.Raster(np.ones((2, 2)), [[1, 1], [0, 0]]), ValueError, "bounds"),
    (lambda: hovcov.Raster(np.ones((2, 2)), [[0, 0]]), ValueError, "bounds"),
    (lambda: hovcov.evaluate(good_diagram(), hovcov.FunctionDensity(lambda q: np.ones((len(q), 1)))),
     ValueError, "FunctionDensity: phi(q) for q of shape"),
    (lambda: hovcov.evaluate(good_diagram(), hovcov.FunctionDensity(lambda q: -np.ones(len(q)))),
     ValueError, "phi must be finite and >= 0"),
    (lambda: hovcov.evaluate(good_diagram(), hovcov.FunctionDensity(lambda q: np.full(len(q), np.nan))),
     ValueError, "phi must be finite"),
    (lambda: hovcov.evaluate(good_diagram(), hovcov.FunctionDensity(lambda q: "x")), TypeError, "phi's result"),
    (lambda: hovcov.FunctionDensity(3), TypeError, ""),
    (lambda: hovcov.simulate(P, SQUARE, 2, controller="lloyd"), ValueError, "unknown law 'lloyd'"),
    (lambda: hovcov.simulate(P, SQUARE, 2, controller=3), TypeError, "controller"),
    (lambda: hovcov.simulate(P, SQUARE, 2, controller=lambda t, p, e: np.zeros((5, 2))), ValueError,
     "controller: the returned velocities: expected shape (6, 2), got (5, 2)"),
    (lambda: hovcov.simulate(P, SQUARE, 2, controller=lambda t, p, e: np.full((6, 2), np.nan)), ValueError,
     "controller: the returned velocities: entry 0"),
    (lambda: hovcov.simulate(P, SQUARE, 2, controller=lambda t, p, e: None), TypeError, "None"),
    (lambda: hovcov.simulate(P, SQUARE, 2, controller=lambda t, p, e: e.gradient, mode="decentralised"),
     ValueError, "centralised mode only"),
    (lambda: hovcov.simulate(P, SQUARE, 2, method="rk45"), ValueError, "unknown integrator 'rk45'"),
    (lambda: hovcov.simulate(P, SQUARE, 2, mode="swarm"), ValueError, "unknown mode"),
    (lambda: hovcov.simulate(P, SQUARE, 2, dt=0), ValueError, "integrator: dt must be finite and > 0"),
    (lambda: hovcov.simulate(P, SQUARE, 2, dt=math.inf), ValueError, "dt = inf must be finite"),
    (lambda: hovcov.simulate(P, SQUARE, 2, t_end=-1), ValueError, "t_end"),
    (lambda: hovcov.simulate(P, SQUARE, 2, tolerance=0), ValueError, "tolerance"),
    (lambda: hovcov.simulate(P, SQUARE, 2, max_steps=0), ValueError, "max_steps"),
    (lambda: hovcov.simulate(P, SQUARE, 2, gain=0), ValueError, "gain"),
    (lambda: hovcov.simulate(P, SQUARE, 2, max_speed=-1), ValueError, "max_speed"),
    (lambda: hovcov.simulate(P, SQUARE, 2, separation=(0, 1)), ValueError, "radius"),
    (lambda: hovcov.simulate(P, SQUARE, 2, separation={"radius": 0.1, "gian": 1}), ValueError, "unknown key 'gian'"),
    (lambda: hovcov.simulate(P, SQUARE, 2, separation=0.1), TypeError, "separation"),
    (lambda: hovcov.simulate(P, SQUARE, 2, every=0), ValueError, "every"),
    (lambda: hovcov.simulate(P, SQUARE, 2, threads=-2), ValueError, "threads"),
    (lambda: hovcov.simulate(P, SQUARE, 2, observer="print"), TypeError, "observer"),
    (lambda: hovcov.simulate(P + 1, SQUARE, 2), ValueError, "simulate: initial agent 0 is not inside the region"),
    (lambda: hovcov.simulate(P, SQUARE, 3, cost=hovcov.BistaticRadar(), controller=lambda t, p, e: e.gradient),
     ValueError, "bistatic_radar"),
    (lambda: hovcov.load_scenario(42), TypeError, "load_scenario: expected a path"),
    (lambda: hovcov.load_scenario("/nonexistent/s.yaml"), OSError, "/nonexistent/s.yaml"),
    (lambda: hovcov.parse_scenario("order: [", "s.yaml"), ValueError, "s.yaml:"),
    (lambda: hovcov.parse_scenario("region: {polygon: [[0,0],[1,0],[1,1],[0,1]]}\norder: 2\n"
                                   "agents: {random: {count: 5, seed: 1}}\ncost: {type: sum_sq, q: 1}\n",
                                   "s.yaml"), ValueError, "s.yaml:4:"),
    (lambda: hovcov.run(42), TypeError, "expected a path"),
    (lambda: hovcov.Raster(np.ones((2, 2)), [[0, 0], [1, math.nan]]), ValueError, "Raster: bounds: entry 3"),
    (lambda: hovcov.Raster(np.full((2, 2), math.inf), [[0, 0], [1, 1]]), ValueError, "finite"),
    (lambda: hovcov.GaussianMixture([1], [[0, math.nan]], [[[1, 0], [0, 1]]]), ValueError, "means: entry 1"),
    (lambda: hovcov.GaussianMixture([1], [[0, 0]], [[[1, 0], [0, math.inf]]]), ValueError, ""),
    (lambda: hovcov.evaluate(good_diagram(), threads=-1), ValueError, "threads"),
    (lambda: hovcov.evaluate(good_diagram(), threads="2"), TypeError, "threads: expected an int"),
    (lambda: hovcov.simulate(P, SQUARE, 2, dt="0.1"), TypeError, "dt: expected a number"),
    (lambda: hovcov.simulate(P, SQUARE, 2, max_steps=1.5), TypeError, "max_steps: expected an int"),
    (lambda: hovcov.simulate(P, SQUARE, 2, method=3), TypeError, ""),
    (lambda: hovcov.simulate(P, [[0, 0], [1, 0]], 2), ValueError, ""),
]

SCENARIO = ("region: {polygon: [[0,0],[1,0],[1,1],[0,1]]}\norder: 2\n"
            "agents: {random: {count: 5, seed: 1}}\nintegrator: {t_end: 0.2}\n")
CASES += [
    (lambda: hovcov.run(hovcov.parse_scenario(SCENARIO + "events: [{t: 0.1, leave: [0]}]\n")), ValueError,
     "hovcov.run: scenario events"),
    (lambda: hovcov.parse_scenario(SCENARIO, overrides={"order": 5}), ValueError, "order"),
    (lambda: hovcov.parse_scenario(SCENARIO, overrides={"order.x": 1}), ValueError,
     "overrides['order.x'] = 1: order.x: order is not a mapping"),
    (lambda: hovcov.parse_scenario(SCENARIO, overrides={"region.polygon.9": 1}), ValueError,
     "region.polygon.9: region.polygon is a sequence of 4, so '9' is not an index of it"),
    (lambda: hovcov.parse_scenario(SCENARIO, overrides={"a..b": 1}), ValueError, "the key must be a dotted path"),
    (lambda: hovcov.parse_scenario(SCENARIO, overrides={"integrator.dt": math.nan}), TypeError, "integrator.dt"),
    (lambda: hovcov.parse_scenario(SCENARIO, overrides={"integrator.dt": object()}), TypeError, "integrator.dt"),
    (lambda: hovcov.parse_scenario(SCENARIO, overrides={1: 2}), TypeError, "keys must be str"),
    (lambda: hovcov.parse_scenario(SCENARIO, overrides=[("order", 1)]), TypeError, "dict"),
    (lambda: hovcov.parse_scenario(SCENARIO, overrides={"controller.tpye": "centroid"}), ValueError, "type"),
    (lambda: hovcov.run(hovcov.parse_scenario(SCENARIO), observer=1), TypeError, "observer"),
]


@pytest.mark.parametrize("index", range(len(CASES)))
def test_broken_input(index):
    call, exception, fragment = CASES[index]
    with pytest.raises(exception) as info:
        call()
    assert type(info.value) is exception or exception is OSError
    assert fragment in str(info.value)


def test_scenario_errors_name_file_line_and_key(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(SCENARIO.replace("order: 2", "order: 9"))
    with pytest.raises(ValueError, match=r"bad\.yaml:2:8: order"):
        hovcov.load_scenario(path)


def test_scenario_pickles_and_overrides(tmp_path):
    s = hovcov.parse_scenario(SCENARIO, str(tmp_path / "s.yaml"))
    t = pickle.loads(pickle.dumps(s))
    assert t.yaml == s.yaml and t.source == s.source and np.array_equal(t.positions, s.positions)
    u = s.with_overrides({"agents.random.seed": 2, "order": 1, "controller": {"type": "centroid"}})
    assert u.order == 1 and u.controller["type"] == "centroid" and s.order == 2
    assert not np.array_equal(u.positions, s.positions)
    assert np.array_equal(u.positions, hovcov.parse_scenario(SCENARIO.replace("seed: 1", "seed: 2")).positions)
    assert u.integrator == {"method": "rk4", "dt": 0.05, "t_end": 0.2, "tolerance": 1e-8}
    # Overrides survive pickling (a Dask worker gets the same scenario), and apply after earlier ones.
    v = pickle.loads(pickle.dumps(u))
    assert v.yaml == u.yaml and v.order == 1 and np.array_equal(v.positions, u.positions)
    w = u.with_overrides({"density": {"type": "gaussian_mixture", "components": [
        {"weight": 1, "mean": [0.5, 0.5], "cov": [[0.1, 0], [0, 0.1]]}]}})
    w = w.with_overrides({"density.components.0.weight": 3})
    assert w.order == 1 and w.controller["type"] == "centroid" and "weight: 3" in w.yaml
