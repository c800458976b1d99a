# SPDX-License-Identifier: GPL-3.0-or-later
"""Parameter sweeps: the Cartesian product of scenario overrides, run locally or on Dask."""
def sweep(scenario, grid, client=None, jobs=None):
    raise NotImplementedError
