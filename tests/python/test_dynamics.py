# SPDX-License-Identifier: GPL-3.0-or-later
"""simulate(dynamics=...): unicycles and double integrators equal `hovcov-sim run` bit for bit
(trajectory.csv's theta and vx,vy columns), the dict form equals the classes, the models' limits
hold on the recorded states, and broken arguments raise with the parameter's name."""
import math
import subprocess

import numpy as np
import pytest

import hovcov
from conftest import random_sites

SHORT = ["--set", "integrator.t_end=1", "--set", "output.png=false", "--quiet"]


def cli_run(exe, scenario, out):
    subprocess.run([exe, "run", str(scenario), "--out", str(out), *SHORT], check=True, capture_output=True)
    table = np.loadtxt(out / "trajectory.csv", delimiter=",", skiprows=1, ndmin=2)
    header = (out / "trajectory.csv").read_text().splitlines()[0].split(",")
    return header, table


def simulate_like(s, dynamics):
    return hovcov.simulate(s.positions, s.region, s.order, density=s.density, cost=s.cost,
                           gain=s.controller["gain"], method=s.integrator["method"],
                           dt=s.integrator["dt"], t_end=1.0, every=s.output["every"], dynamics=dynamics)


def test_unicycles_equal_cli_trajectory(hovcov_sim, scenarios, tmp_path):
    path = scenarios / "unicycles_order2.yaml"
    header, table = cli_run(hovcov_sim, path, tmp_path / "out")
    assert header == ["t", "agent", "x", "y", "theta"]
    s = hovcov.load_scenario(path)
    n = s.num_agents
    r = simulate_like(s, hovcov.Unicycle(max_speed=0.2, max_turn_rate=2.0, lookahead=0.05, headings=0.0))
    assert r.dynamics == "unicycle"
    assert np.array_equal(table[:, 0].reshape(-1, n)[:, 0], r.t)
    assert np.array_equal(table[:, 2:4].reshape(-1, n, 2), r.positions)
    assert np.array_equal(table[:, 4].reshape(-1, n), r.theta)
    # run() records the same state; the dict form is the same model.
    ran = hovcov.run(s, overrides={"integrator.t_end": 1})
    assert np.array_equal(ran.theta, r.theta) and np.array_equal(ran.positions, r.positions)
    as_dict = simulate_like(s, {"type": "unicycle", "max_speed": 0.2, "max_turn_rate": 2.0,
                                "lookahead": 0.05, "headings": 0})
    assert np.array_equal(as_dict.theta, r.theta)
    # The velocity lies along the heading and inside the speed limit at every recorded state.
    h = np.stack([np.cos(r.theta), np.sin(r.theta)], axis=-1)
    cross = r.velocities[..., 0] * h[..., 1] - r.velocities[..., 1] * h[..., 0]
    assert np.all(np.abs(cross) <= 1e-15 + 1e-12 * np.linalg.norm(r.velocities, axis=-1))
    assert np.linalg.norm(r.velocities, axis=-1).max() <= 0.2 * (1 + 1e-15)


def test_double_integrators_equal_cli_trajectory(hovcov_sim, scenarios, tmp_path):
    path = scenarios / "double_integrators_order2.yaml"
    header, table = cli_run(hovcov_sim, path, tmp_path / "out")
    assert header == ["t", "agent", "x", "y", "vx", "vy"]
    s = hovcov.load_scenario(path)
    n = s.num_agents
    r = simulate_like(s, hovcov.DoubleIntegrator(max_accel=0.5, damping=0.5))
    assert r.theta is None and r.dynamics == "double_integrator"
    assert np.array_equal(table[:, 2:4].reshape(-1, n, 2), r.positions)
    assert np.array_equal(table[:, 4:6].reshape(-1, n, 2), r.velocities)
    as_dict = simulate_like(s, {"type": "double_integrator", "max_accel": 0.5, "damping": 0.5})
    assert np.array_equal(as_dict.velocities, r.velocities)


def test_initial_state_is_used(square):
    P = random_sites(6, 4)
    theta = np.linspace(0, 3, 6)
    r = hovcov.simulate(P, square, 2, t_end=0.1, dynamics=hovcov.Unicycle(headings=theta))
    assert np.array_equal(r.theta[0], theta)
    v = np.full((6, 2), 0.01)
    r = hovcov.simulate(P, square, 2, t_end=0.1, dynamics=hovcov.DoubleIntegrator(velocities=v))
    assert np.array_equal(r.velocities[0], v)
    single = hovcov.simulate(P, square, 2, t_end=0.1)
    same = hovcov.simulate(P, square, 2, t_end=0.1, dynamics=hovcov.SingleIntegrator())
    assert np.array_equal(single.positions, same.positions) and single.theta is None


P6 = random_sites(6, 1)
SQUARE = [[0, 0], [1, 0], [1, 1], [0, 1]]

BROKEN = [
    (lambda: hovcov.Unicycle(max_speed=0), ValueError, "dynamics: max_speed = 0.000000 must be > 0"),
    (lambda: hovcov.Unicycle(max_turn_rate=math.nan), ValueError, "dynamics: max_turn_rate"),
    (lambda: hovcov.Unicycle(lookahead=-1), ValueError, "dynamics: lookahead must be finite and > 0"),
    (lambda: hovcov.Unicycle(headings="north"), TypeError, "dynamics: headings"),
    (lambda: hovcov.Unicycle(headings=[0, math.inf]), ValueError, "dynamics: headings"),
    (lambda: hovcov.Unicycle(0.2), TypeError, ""),  # keyword-only: which limit is meant
    (lambda: hovcov.DoubleIntegrator(damping=-0.1), ValueError, "dynamics: damping must be finite and >= 0"),
    (lambda: hovcov.DoubleIntegrator(max_accel="1"), TypeError, "dynamics: max_accel"),
    (lambda: hovcov.DoubleIntegrator(velocities=[1, 2]), ValueError, "dynamics: velocities: expected shape (n, 2)"),
    (lambda: hovcov.simulate(P6, SQUARE, 2, dynamics="unicycle"), TypeError, "dynamics: expected None"),
    (lambda: hovcov.simulate(P6, SQUARE, 2, dynamics={"type": "tank"}), ValueError, "dynamics: unknown type 'tank'"),
    (lambda: hovcov.simulate(P6, SQUARE, 2, dynamics={"type": "unicycle", "max_accel": 1}), ValueError,
     "dynamics: unknown key 'max_accel' for type unicycle"),
    (lambda: hovcov.simulate(P6, SQUARE, 2, dynamics={"type": 3}), TypeError, "dynamics: type must be a str"),
    (lambda: hovcov.simulate(P6, SQUARE, 2, dynamics=hovcov.Unicycle(headings=[0, 1, 2])), ValueError,
     "headings: expected 1 or 6 values, got 3"),
    (lambda: hovcov.simulate(P6, SQUARE, 2, dynamics=hovcov.DoubleIntegrator(velocities=np.zeros((5, 2)))),
     ValueError, "velocities: expected 6 values, got 5"),
]


@pytest.mark.parametrize("index", range(len(BROKEN)))
def test_broken_dynamics(index):
    call, error, message = BROKEN[index]
    with pytest.raises(error) as info:
        call()
    assert message in str(info.value)
