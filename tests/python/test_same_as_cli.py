# SPDX-License-Identifier: GPL-3.0-or-later
"""Python equals the C++ CLI bit for bit: `hovcov-sim partition --json`, `evaluate --json` and
the paper run's trajectory.csv / cost.csv. Both write and read numbers in shortest round-trip
form, so float() of the CLI's text is the C++ double exactly; comparisons are ==, no tolerance."""
import json
import subprocess

import numpy as np
import pytest

import hovcov

ALL = ["paper_order2_50", "hotspots_order2", "supermarkets_order2", "tdoa_order3",
       "bistatic_radar_order2", "separation_order2", "lloyd_order1_50"]


def cli(exe, *args):
    return subprocess.run([exe, *map(str, args)], check=True, capture_output=True, text=True).stdout


@pytest.mark.parametrize("name", ALL)
def test_partition_equals_cli_json(hovcov_sim, scenarios, name):
    path = scenarios / f"{name}.yaml"
    doc = json.loads(cli(hovcov_sim, "partition", path, "--json", "-"))
    s = hovcov.load_scenario(path)
    d = hovcov.OrderKDiagram(s.positions, s.region, s.order)
    assert doc["order"] == d.order
    assert np.array_equal(np.array(doc["sites"]), d.sites)
    assert np.array_equal(np.array(doc["region"]), d.region.vertices)
    assert len(doc["cells"]) == d.num_cells
    polygons, areas, centroids, T = d.cell_polygons, d.cell_areas, d.cell_centroids, d.cell_sites
    for c, cell in enumerate(doc["cells"]):
        assert cell["sites"] == T[c].tolist()
        assert np.array_equal(np.array(cell["polygon"]), polygons[c])
        assert cell["area"] == areas[c]
        assert cell["centroid"] == centroids[c].tolist()
    assert doc["neighbors"] == [d.neighbors(i) for i in range(d.num_sites)]
    # Masses: the area and centroid for phi = 1 (written as such), else the cell masses of an
    # evaluation under the scenario's density (partition's are made with sum_sq).
    if isinstance(s.density, hovcov.Uniform):
        mass, mass_centroid = areas, centroids
    else:
        e = hovcov.evaluate(d, s.density, hovcov.SumSq(), rel_tol=s.quadrature["tolerance"])
        mass, mass_centroid = e.cell_mass, e.cell_mass_centroid
    assert [c["mass"] for c in doc["cells"]] == mass.tolist()
    assert [c["mass_centroid"] for c in doc["cells"]] == mass_centroid.tolist()


@pytest.mark.parametrize("name", ALL)
def test_evaluate_equals_cli_json(hovcov_sim, scenarios, name):
    path = scenarios / f"{name}.yaml"
    doc = json.loads(cli(hovcov_sim, "evaluate", path, "--json", "-"))
    s = hovcov.load_scenario(path)
    d = hovcov.OrderKDiagram(s.positions, s.region, s.order)
    # The scenario's quadrature tolerance, as the command line uses (the radar's is 1e-8).
    e = hovcov.evaluate(d, density=s.density, cost=s.cost, rel_tol=s.quadrature["tolerance"])
    assert doc["H"] == e.H
    agents = doc["agents"]
    assert [a["position"] for a in agents] == s.positions.tolist()
    assert [a["gradient"] for a in agents] == e.gradient.tolist()
    assert [a["mass_W"] for a in agents] == e.mass_W.tolist()
    assert [a["centroid_W"] for a in agents] == e.centroid_W.tolist()
    assert [a["neighbors"] for a in agents] == [d.neighbors(i) for i in range(d.num_sites)]


def read_csv(path):
    return np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)


def test_paper_run_equals_cli_trajectory(hovcov_sim, scenarios, tmp_path):
    path = scenarios / "paper_order2_50.yaml"
    # output.png off: the figures are not what is compared, and cost CI seconds.
    yaml = path.read_text().replace("png: true", "png: false")
    local = tmp_path / "paper.yaml"
    local.write_text(yaml)
    cli(hovcov_sim, "run", local, "--out", tmp_path / "out", "--quiet")
    r = hovcov.run(local)
    n = r.positions.shape[1]
    trajectory = read_csv(tmp_path / "out" / "trajectory.csv")
    assert r.positions.shape == (1001, 50, 2)
    assert np.array_equal(trajectory[:, 0].reshape(-1, n)[:, 0], r.t)
    assert np.array_equal(trajectory[:, 1].reshape(-1, n), np.tile(np.arange(n), (len(r.t), 1)))
    assert np.array_equal(trajectory[:, 2:].reshape(-1, n, 2), r.positions)
    cost = read_csv(tmp_path / "out" / "cost.csv")
    assert np.array_equal(cost, np.column_stack([r.t, r.H, r.grad_norm, r.min_separation]))
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    for key, value in summary.items():
        if key not in ("wall_seconds", "scenario", "command"):  # how each was invoked
            assert r.summary[key] == value, key
    assert set(r.summary) == set(summary)


def test_output_every_is_followed(hovcov_sim, scenarios, tmp_path):
    path = scenarios / "separation_order2.yaml"
    local = tmp_path / "s.yaml"
    text = path.read_text().replace("png: true", "png: false")
    local.write_text(text)
    s = hovcov.load_scenario(local, overrides={"output.every": 7, "integrator.t_end": 3})
    local.write_text(s.yaml)
    cli(hovcov_sim, "run", local, "--out", tmp_path / "out", "--quiet")
    r = hovcov.run(s)
    cost = read_csv(tmp_path / "out" / "cost.csv")
    assert np.array_equal(cost, np.column_stack([r.t, r.H, r.grad_norm, r.min_separation]))
    assert r.t[-1] == 3.0 and len(r.t) == len(range(0, r.steps + 1, 7)) + (r.steps % 7 != 0)


@pytest.mark.parametrize("name", ["unicycles_order2", "double_integrators_order2", "target_crossing_order2"])
def test_agent_models_and_moving_density_run_equal_cli(hovcov_sim, scenarios, tmp_path, name):
    """run() takes agents.dynamics and a moving density from the scenario as the CLI does: the
    positions (and H) are the CLI's bits; the CLI's extra columns hold the model's state."""
    yaml = (scenarios / f"{name}.yaml").read_text().replace("png: true", "png: false")
    yaml = yaml.replace("t_end: 30", "t_end: 1").replace("t_end: 12", "t_end: 0.5")
    local = tmp_path / f"{name}.yaml"
    local.write_text(yaml)
    cli(hovcov_sim, "run", local, "--out", tmp_path / "out", "--quiet")
    r = hovcov.run(local)
    n = r.positions.shape[1]
    header = (tmp_path / "out" / "trajectory.csv").read_text().splitlines()[0]
    expected = {"unicycles_order2": "t,agent,x,y,theta", "double_integrators_order2": "t,agent,x,y,vx,vy",
                "target_crossing_order2": "t,agent,x,y"}[name]
    assert header == expected
    trajectory = read_csv(tmp_path / "out" / "trajectory.csv")
    assert np.array_equal(trajectory[:, 2:4].reshape(-1, n, 2), r.positions)
    cost = read_csv(tmp_path / "out" / "cost.csv")
    assert np.array_equal(cost[:, 1], r.H)
