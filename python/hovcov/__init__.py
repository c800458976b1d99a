# SPDX-License-Identifier: GPL-3.0-or-later
"""hovcov: exact order-k Voronoi diagrams and higher-order Voronoi coverage control.

The classes and functions are the C++ library's (the extension module ``hovcov._hovcov``);
this package adds only what is Python's own: :func:`sweep` (local threads or a Dask client)
and the matplotlib helpers in :mod:`hovcov.plot`.

>>> import numpy as np, hovcov
>>> Q = hovcov.Region([[0, 0], [1, 0], [1, 1], [0, 1]])
>>> d = hovcov.OrderKDiagram(np.random.default_rng(1).random((20, 2)), Q, 2)
>>> e = hovcov.evaluate(d, density=hovcov.Uniform(), cost=hovcov.SumSq())
>>> e.gradient.shape
(20, 2)
"""
from ._hovcov import (
    BistaticRadar,
    Cost,
    Density,
    DoubleIntegrator,
    Dynamics,
    Evaluation,
    FunctionDensity,
    GaussianMixture,
    Max,
    OrderKDiagram,
    PNorm,
    Raster,
    Region,
    Scenario,
    Sum,
    SingleIntegrator,
    SumSq,
    Trajectory,
    Unicycle,
    Uniform,
    __version__,
    evaluate,
    load_scenario,
    parse_scenario,
    run,
    simulate,
)
from .sweep import sweep

__all__ = [
    "BistaticRadar", "Cost", "Density", "DoubleIntegrator", "Dynamics", "Evaluation",
    "FunctionDensity", "GaussianMixture", "Max", "OrderKDiagram", "PNorm", "Raster", "Region",
    "Scenario", "SingleIntegrator", "Sum", "SumSq", "Trajectory", "Unicycle", "Uniform", "__version__", "evaluate", "load_scenario", "parse_scenario",
    "run", "simulate", "sweep",
]
