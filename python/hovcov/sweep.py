# SPDX-License-Identifier: GPL-3.0-or-later
"""Parameter sweeps: the Cartesian product of scenario overrides, run in local threads or on a
dask.distributed cluster, collected in a pandas DataFrame.

Each run is ``run(scenario.with_overrides(overrides), threads=1, record=False)``: the
library validates every overridden scenario (all of them before the first run starts, so a bad
value fails the sweep at once, naming its key), and the runs are deterministic, so the table is
the same wherever they ran (``wall_seconds`` apart).
"""
import itertools
import os
from concurrent.futures import ThreadPoolExecutor

from . import _hovcov

#: The result columns after the grid's keys (``hovcov-sim sweep``'s sweep.csv, less ``dir``).
RESULT_COLUMNS = ["H_initial", "H_final", "steps", "converged", "wall_seconds"]


def _combinations(grid):
    if not isinstance(grid, dict) or not grid:
        raise TypeError("sweep: grid must be a non-empty dict {dotted scenario key: values}")
    keys, values = [], []
    for key, vals in grid.items():
        if not isinstance(key, str):
            raise TypeError(f"sweep: grid keys must be str (dotted scenario keys), got {key!r}")
        if isinstance(vals, (str, bytes)) or not hasattr(vals, "__iter__"):
            raise TypeError(f"sweep: grid[{key!r}] must be an iterable of values, got {vals!r}")
        vals = [v.item() if hasattr(v, "item") else v for v in vals]  # numpy scalars as Python's
        if not vals:
            raise ValueError(f"sweep: grid[{key!r}] has no values")
        keys.append(key)
        values.append(vals)
    return keys, [dict(zip(keys, combo)) for combo in itertools.product(*values)]


def _run_one(scenario, overrides):
    """One run of the sweep (also what a Dask worker executes; a Scenario pickles)."""
    r = _hovcov.run(scenario, threads=1, record=False)
    s = r.summary
    return {**overrides, **{c: s[c] for c in RESULT_COLUMNS}}


def sweep(scenario, grid, client=None, jobs=None):
    """Runs the scenario once per combination of the grid's values and returns a DataFrame.

    scenario: a Scenario or a path. grid: {dotted key: values}, e.g.
    ``{"agents.random.seed": range(20), "order": [1, 2, 3]}``; the first key varies slowest.
    client: a ``dask.distributed.Client`` to run on its cluster, or None to run here in
    ``jobs`` threads (default: all cores; the library releases the GIL). The DataFrame has one
    row per run in grid order: the keys' values, then H_initial, H_final, steps, converged,
    wall_seconds. The results do not depend on where the runs went.
    """
    import pandas as pd

    if not isinstance(scenario, _hovcov.Scenario):
        scenario = _hovcov.load_scenario(scenario)
    keys, combos = _combinations(grid)
    # every run's scenario is valid before any starts
    args = [(scenario.with_overrides(o), o) for o in combos]
    if client is not None and not (hasattr(client, "map") and hasattr(client, "gather")):
        raise TypeError(f"sweep: client must be a dask.distributed.Client or None, got {type(client).__name__}")
    if client is not None:
        futures = client.map(_run_one, *zip(*args), pure=False)
        rows = client.gather(futures)
    else:
        if jobs is not None and (not isinstance(jobs, int) or isinstance(jobs, bool) or jobs < 1):
            raise ValueError(f"sweep: jobs = {jobs!r} must be an int >= 1")
        with ThreadPoolExecutor(jobs or os.cpu_count() or 1) as pool:
            rows = list(pool.map(lambda a: _run_one(*a), args))
    return pd.DataFrame(rows, columns=keys + RESULT_COLUMNS)
