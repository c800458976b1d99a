#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""What an evaluation costs at each quadrature tolerance, against the diagram build.

Loads a scenario (default: the shipped bistatic radar), with KEY=VALUE overrides, each value
in JSON (e.g. 'cost={"type": "pnorm", "p": 3}'), builds its order-k diagram at the initial
positions, and evaluates it on one thread at rel_tol 1e-2 .. 1e-10. Reports the best of
3 process-CPU times, the ratio to the build (the issue's 10x budget), and the true errors of H
and of the gradient against a rel_tol 1e-13 evaluation. The point: whether any tolerance, even
one far looser than the required accuracy, brings the adaptive quadrature within the budget.

    scripts/cost-tolerance.py build/release [SCENARIO [KEY=VALUE ...]]
"""
import json
import os
import sys
import time


def best_cpu(f, reps):
    best = float("inf")
    for _ in range(reps):
        t0 = time.process_time()
        out = f()
        best = min(best, time.process_time() - t0)
    return out, best


def main():
    build = sys.argv[1]
    scenario = sys.argv[2] if len(sys.argv) > 2 else "data/scenarios/bistatic_radar_order2.yaml"
    overrides = {k: json.loads(v) for k, v in (a.split("=", 1) for a in sys.argv[3:])}
    reps = 3
    sys.path.insert(0, os.path.join(build, "python"))
    import numpy as np
    import hovcov

    s = hovcov.load_scenario(scenario, overrides)
    diagram = lambda: hovcov.OrderKDiagram(s.positions, s.region, s.order, threads=1)
    d = diagram()
    _, build_time = best_cpu(lambda: [diagram() for _ in range(50)], reps)
    build_time /= 50
    evaluate = lambda tol: hovcov.evaluate(d, s.density, s.cost, rel_tol=tol, threads=1)
    ref = evaluate(1e-13)
    print(f"{scenario} {overrides or ''}: {s.num_agents} agents, order {s.order}, {d.num_cells} cells")
    print(f"build {build_time * 1e3:.3f} ms CPU; 10x budget {10 * build_time * 1e3:.2f} ms")
    print("| rel_tol | evaluate CPU | x build | rel. error of H | rel. error of the gradient |")
    print("|---|---|---|---|---|")
    for tol in [1e-2, 1e-3, 1e-4, 1e-6, 1e-8, 1e-10]:
        e, t = best_cpu(lambda: evaluate(tol), reps)
        g = np.abs(e.gradient - ref.gradient).max() / np.abs(ref.gradient).max()
        print(f"| {tol:g} | {t * 1e3:.2f} ms | {t / build_time:.0f} | {abs(e.H - ref.H) / abs(ref.H):.1e} | {g:.1e} |")


if __name__ == "__main__":
    main()
