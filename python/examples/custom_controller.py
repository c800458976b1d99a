# SPDX-License-Identifier: GPL-3.0-or-later
"""Your own control law without touching C++: a saturated blend of the gradient and centroid
laws, written in numpy, compared with the built-in gradient law on the paper's scenario.

controller(t, positions, evaluation) returns the (n, 2) velocities; evaluation has H,
gradient (n, 2), mass_W (n,), centroid_W (n, 2) and the diagram at that state.
"""
import pathlib

import numpy as np

import hovcov

ROOT = pathlib.Path(__file__).resolve().parents[2]
s = hovcov.load_scenario(ROOT / "data/scenarios/paper_order2_50.yaml")


def blended(t, positions, evaluation, gain=1.0, max_speed=0.05):
    v = -gain * evaluation.gradient + 0.5 * gain * (evaluation.centroid_W - positions)
    speed = np.linalg.norm(v, axis=1, keepdims=True)
    return v * np.minimum(1.0, max_speed / np.maximum(speed, 1e-300))


mine = hovcov.simulate(s.positions, s.region, s.order, controller=blended, t_end=20.0)
builtin = hovcov.simulate(s.positions, s.region, s.order, controller="gradient", t_end=20.0)
print(f"blended law:  H {mine.H_initial:.6f} -> {mine.H_final:.6f} in {mine.steps} steps")
print(f"gradient law: H {builtin.H_initial:.6f} -> {builtin.H_final:.6f} in {builtin.steps} steps")
