# SPDX-License-Identifier: GPL-3.0-or-later
"""simulate(): Python control laws and observers, batched FunctionDensity, threads."""
import threading
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import hovcov
from conftest import random_sites

MIXTURE = dict(weights=[1.0, 0.5], means=[[0.3, 0.6], [0.7, 0.3]],
               covs=[[[0.05, 0.01], [0.01, 0.08]], [[0.02, 0.0], [0.0, 0.03]]])


def same_run(a, b):
    for name in ("t", "positions", "H", "grad_norm", "min_separation", "final_positions"):
        assert np.array_equal(getattr(a, name), getattr(b, name)), name
    assert (a.steps, a.converged, a.interrupted) == (b.steps, b.converged, b.interrupted)


@pytest.mark.parametrize("method, t_end", [("rk4", 3.0), ("euler", 3.0), ("dopri5", 5.0)])
def test_python_gradient_law_equals_builtin_bit_for_bit(square, method, t_end):
    P = random_sites(25, 1)
    builtin = hovcov.simulate(P, square, 2, method=method, t_end=t_end, gain=2.0)
    calls = []

    def law(t, positions, evaluation):
        calls.append(t)
        assert positions.shape == (25, 2) and evaluation.gradient.shape == (25, 2)
        return -2.0 * evaluation.gradient

    mine = hovcov.simulate(P, square, 2, method=method, t_end=t_end, controller=law)
    same_run(builtin, mine)
    if method == "rk4":  # the Python law's loop in a two-thread arena: the same bits
        same_run(mine, hovcov.simulate(P, square, 2, method=method, t_end=t_end, threads=2,
                                       controller=lambda t, p, e: -2.0 * e.gradient))
    assert builtin.rejected_steps == mine.rejected_steps
    assert len(calls) == mine.rhs_evaluations


def test_python_centroid_law_equals_builtin(square):
    P = random_sites(20, 2)
    builtin = hovcov.simulate(P, square, 3, controller="centroid", t_end=2.0)
    mine = hovcov.simulate(P, square, 3, t_end=2.0,
                           controller=lambda t, p, e: 1.0 * (e.centroid_W - p))
    same_run(builtin, mine)


def test_function_density_equals_the_library_density_bit_for_bit(square):
    """A FunctionDensity that returns a library density's values gives that density's bits:
    the batched passes read phi at exactly the points the pointwise quadrature uses."""
    gm = hovcov.GaussianMixture(**MIXTURE)
    calls = []

    def phi(q):
        calls.append(len(q))
        return gm(q)

    d = hovcov.OrderKDiagram(random_sites(30, 3), square, 2)
    for cost in (hovcov.SumSq(), hovcov.Max(), hovcov.PNorm(3)):
        a = hovcov.evaluate(d, gm, cost)
        b = hovcov.evaluate(d, hovcov.FunctionDensity(phi), cost)
        for name in ("H", "gradient", "mass_W", "centroid_W", "cell_H", "cell_mass"):
            assert np.array_equal(getattr(a, name), getattr(b, name)), name
    assert max(calls) > 1000  # batches, not points
    builtin = hovcov.simulate(random_sites(15, 4), square, 2, density=gm, t_end=1.0)
    mine = hovcov.simulate(random_sites(15, 4), square, 2, density=hovcov.FunctionDensity(gm), t_end=1.0)
    same_run(builtin, mine)


def test_observer_sees_every_step_and_may_stop(square):
    P = random_sites(20, 5)
    seen = []

    def observer(t, positions, evaluation):
        seen.append((t, positions.copy(), evaluation.H, evaluation.diagram.num_cells))
        return len(seen) < 5

    r = hovcov.simulate(P, square, 2, observer=observer)
    assert r.interrupted and not r.converged and r.steps == 4 and len(seen) == 5
    assert np.array_equal([s[0] for s in seen], r.t) and np.array_equal(r.H, [s[2] for s in seen])
    assert np.array_equal(np.stack([s[1] for s in seen]), r.positions)
    # None (or any true value) goes on; the run is the same as without an observer.
    full = hovcov.simulate(P, square, 2, t_end=1.0, observer=lambda *a: None)
    same_run(full, hovcov.simulate(P, square, 2, t_end=1.0))


class Boom(Exception):
    pass


@pytest.mark.parametrize("where", ["observer", "controller", "phi"])
def test_callback_exceptions_propagate_unchanged(square, where):
    error = Boom("from the callback")
    count = [0]

    def fail(*args):
        count[0] += 1
        if count[0] == 3:
            raise error
        if where == "controller":
            return -args[2].gradient
        if where == "phi":
            return np.ones(len(args[0]))
        return True

    kwargs = {"observer": fail} if where == "observer" else {}
    if where == "controller":
        kwargs["controller"] = fail
    if where == "phi":
        kwargs["density"] = hovcov.FunctionDensity(fail)
    with pytest.raises(Boom) as info:
        hovcov.simulate(random_sites(10, 6), square, 2, t_end=1.0, **kwargs)
    assert info.value is error
    # The interpreter and the library are fine afterwards.
    assert hovcov.simulate(random_sites(10, 6), square, 2, t_end=0.1).steps == 2


def test_record_every_and_summary(square):
    P = random_sites(12, 7)
    r = hovcov.simulate(P, square, 2, t_end=1.0, every=3)
    assert r.steps == 20 and list(r.t) == pytest.approx([0, .15, .3, .45, .6, .75, .9, 1.0])
    assert r.positions.shape == (8, 12, 2) and r.H.shape == r.grad_norm.shape == (8,)
    assert r.summary["steps"] == 20 and r.summary["H_final"] == r.H[-1] == r.H_final
    bare = hovcov.simulate(P, square, 2, t_end=1.0, record=False)
    assert bare.t.shape == (0,) and np.array_equal(bare.final_positions, r.final_positions)


def test_threads_and_concurrent_python_threads_give_the_same_bits(square):
    P = random_sites(40, 8)
    reference = hovcov.simulate(P, square, 2, t_end=1.0, threads=1)
    kwargs = [dict(threads=2), dict(threads=0), dict(threads=1), dict(threads=2)]
    with ThreadPoolExecutor(4) as pool:
        runs = list(pool.map(lambda kw: hovcov.simulate(P, square, 2, t_end=1.0, **kw), kwargs))
    for r in runs:
        same_run(reference, r)


def test_gil_is_released_while_the_library_works(square):
    """A Python thread keeps running while another one is inside a long build."""
    ticks, done = [], threading.Event()

    def ticker():
        while not done.is_set():
            ticks.append(1)
            done.wait(0.001)

    t = threading.Thread(target=ticker)
    t.start()
    before = len(ticks)
    hovcov.OrderKDiagram(random_sites(20000, 9), square, 2, threads=1)
    during = len(ticks) - before
    done.set()
    t.join()
    assert during > 10


def test_decentralised_mode_runs_and_matches_centralised_here(square):
    P = random_sites(15, 10)
    central = hovcov.simulate(P, square, 2, t_end=0.5)
    seen = []
    local = hovcov.simulate(P, square, 2, t_end=0.5, mode="decentralised",
                            observer=lambda t, p, e: seen.append(e))
    assert seen and all(e is None for e in seen)
    assert np.allclose(local.positions, central.positions, rtol=0, atol=1e-12)


def test_ctrl_c_stops_a_run_on_the_main_thread(square):
    """SIGINT during a long run raises KeyboardInterrupt (Python's default handler) promptly."""
    import os
    import signal
    import time
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    start = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        hovcov.simulate(random_sites(200, 11), square, 3, t_end=1e6, tolerance=1e-300)
    assert time.perf_counter() - start < 30
    timer.join()
