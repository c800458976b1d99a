# SPDX-License-Identifier: GPL-3.0-or-later
"""sweep(): the grid's runs, locally and on a dask.distributed LocalCluster of two worker
processes, give the same table (wall_seconds apart), and each row is that run's summary."""
import numpy as np
import pandas as pd
import pytest

import hovcov

SCENARIO = """
region: {polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]}
order: 2
agents: {random: {count: 12, seed: 1}}
integrator: {method: rk4, dt: 0.05, t_end: 1.0}
"""
GRID = {"agents.random.seed": range(3), "order": [1, 2, 3]}


@pytest.fixture(scope="module")
def scenario(tmp_path_factory):
    path = tmp_path_factory.mktemp("sweep") / "s.yaml"
    path.write_text(SCENARIO)
    return hovcov.load_scenario(path)


@pytest.fixture(scope="module")
def local(scenario):
    return hovcov.sweep(scenario, GRID, jobs=2)


def test_local_sweep_rows_are_the_runs(scenario, local):
    assert list(local.columns) == ["agents.random.seed", "order", "H_initial", "H_final", "steps",
                                   "converged", "wall_seconds"]
    assert len(local) == 9
    assert local["agents.random.seed"].tolist() == [0, 0, 0, 1, 1, 1, 2, 2, 2]
    assert local["order"].tolist() == [1, 2, 3] * 3
    for _, row in local.iterrows():
        r = hovcov.run(scenario.with_overrides({"agents.random.seed": int(row["agents.random.seed"]),
                                                "order": int(row["order"])}))
        assert (row["H_initial"], row["H_final"], row["steps"], row["converged"]) == \
            (r.H_initial, r.H_final, r.steps, r.converged)
    # A path works as well as a Scenario; one thread gives the same table.
    same = hovcov.sweep(scenario.source, GRID, jobs=1)
    pd.testing.assert_frame_equal(same.drop(columns="wall_seconds"), local.drop(columns="wall_seconds"))


def test_dask_local_cluster_equals_local_sweep(scenario, local):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        remote = hovcov.sweep(scenario, GRID, client=client)
    pd.testing.assert_frame_equal(remote.drop(columns="wall_seconds"), local.drop(columns="wall_seconds"))
    assert np.all(remote["wall_seconds"] > 0)


@pytest.mark.parametrize("grid, error, fragment", [
    ({}, TypeError, "non-empty dict"),
    ([("order", [1])], TypeError, "non-empty dict"),
    ({"order": 2}, TypeError, "iterable"),
    ({"order": "12"}, TypeError, "iterable"),
    ({"order": []}, ValueError, "no values"),
    ({3: [1]}, TypeError, "keys must be str"),
    ({"order": [1, 20]}, ValueError, "order"),
    ({"integrator.mehtod": ["rk4"]}, ValueError, "mehtod"),
])
def test_broken_grids_fail_before_any_run(scenario, grid, error, fragment):
    with pytest.raises(error, match=fragment):
        hovcov.sweep(scenario, grid)


def test_broken_jobs_client_and_scenario(scenario):
    with pytest.raises(ValueError, match="jobs"):
        hovcov.sweep(scenario, {"order": [1]}, jobs=0)
    with pytest.raises(TypeError, match="client must be"):
        hovcov.sweep(scenario, {"order": [1]}, client="tcp://localhost:8786")
    with pytest.raises(OSError, match="missing.yaml"):
        hovcov.sweep("missing.yaml", {"order": [1]})
