# SPDX-License-Identifier: GPL-3.0-or-later
"""Shared fixtures: where the built module, hovcov-sim and the data scenarios are.

ctest (tests/python/CMakeLists.txt) sets PYTHONPATH to the build tree's package root and
HOVCOV_SIM / HOVCOV_DATA; run by hand, point them there yourself (or install the package).
"""
import os
import pathlib

import numpy as np
import pytest

DATA = pathlib.Path(os.environ.get("HOVCOV_DATA", pathlib.Path(__file__).parents[2] / "data"))


@pytest.fixture
def scenarios():
    return DATA / "scenarios"


@pytest.fixture
def hovcov_sim():
    exe = os.environ.get("HOVCOV_SIM")
    if not exe:
        pytest.skip("HOVCOV_SIM (the hovcov-sim executable) is not set")
    return exe


@pytest.fixture
def square():
    import hovcov
    return hovcov.Region([[0, 0], [1, 0], [1, 1], [0, 1]])


def random_sites(n, seed, lo=0.0, hi=1.0):
    return np.random.default_rng(seed).uniform(lo, hi, size=(n, 2))
