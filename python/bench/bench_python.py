# SPDX-License-Identifier: GPL-3.0-or-later
"""Python against C++, peers in the same run (docs/performance.md, "Python").

1. OrderKDiagram from numpy, n = 50 and 10^4 (k = 2), against hovcov-bench's
   BM_OrderKRandomAgents on the same sites (io::random_points_in, seed 1, which a scenario's
   agents.random gives Python bit for bit).
2. The paper run (data/scenarios/paper_order2_50.yaml, figures off): hovcov.run against
   `hovcov-sim run`, both the simulation's wall_seconds (summary) and the whole call/process.
3. The paper run with a Python controller computing the gradient law from `evaluation`
   against the built-in law (hovcov.simulate both).
Rounds alternate the two sides; figures are medians over rounds, ratios Python / C++.

Usage: PYTHONPATH=build/release/python python3 python/bench/bench_python.py \
         --sim build/release/hovcov-sim --bench build/release/hovcov-bench [--rounds 5]
"""
import argparse
import json
import pathlib
import statistics
import subprocess
import tempfile
import time

import hovcov

ROOT = pathlib.Path(__file__).resolve().parents[2]
SITES = "region: {{polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]}}\norder: 2\nagents: {{random: {{count: {n}, seed: 1}}}}\n"


def cpp_build_ms(bench, n):
    out = subprocess.run([bench, f"--benchmark_filter=^BM_OrderKRandomAgents/{n}/2/real_time$",
                          "--benchmark_format=json", "--benchmark_min_time=1"],
                         check=True, capture_output=True, text=True).stdout
    (row,) = [b for b in json.loads(out)["benchmarks"] if b["run_type"] == "iteration"]
    return row["real_time"]


def python_build_ms(sites, region, seconds=1.0):
    hovcov.OrderKDiagram(sites, region, 2)
    count, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        hovcov.OrderKDiagram(sites, region, 2)
        count += 1
    return (time.perf_counter() - start) / count * 1e3


def cli_run(sim, scenario, out):
    start = time.perf_counter()
    subprocess.run([sim, "run", scenario, "--out", out, "--force", "--quiet"], check=True)
    wall = time.perf_counter() - start
    return json.loads((pathlib.Path(out) / "summary.json").read_text())["wall_seconds"], wall


def python_run(scenario):
    start = time.perf_counter()
    r = hovcov.run(scenario)
    return r.summary["wall_seconds"], time.perf_counter() - start


def timed(f):
    start = time.perf_counter()
    f()
    return time.perf_counter() - start


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sim", required=True)
    ap.add_argument("--bench", required=True)
    ap.add_argument("--rounds", type=int, default=5)
    args = ap.parse_args()
    med = statistics.median
    rows = []

    for n in (50, 10000):
        s = hovcov.parse_scenario(SITES.format(n=n))
        cpp, py = [], []
        for _ in range(args.rounds):
            cpp.append(cpp_build_ms(args.bench, n))
            py.append(python_build_ms(s.positions, s.region))
        rows.append((f"OrderKDiagram n={n} k=2 (ms)", med(cpp), med(py)))

    with tempfile.TemporaryDirectory() as tmp:
        scenario = pathlib.Path(tmp) / "paper.yaml"
        text = (ROOT / "data/scenarios/paper_order2_50.yaml").read_text()
        scenario.write_text(text.replace("png: true", "png: false"))
        s = hovcov.load_scenario(scenario)
        cli_sim, cli_wall, py_sim, py_wall = [], [], [], []
        for _ in range(args.rounds):
            a, b = cli_run(args.sim, scenario, pathlib.Path(tmp) / "out")
            cli_sim.append(a)
            cli_wall.append(b)
            a, b = python_run(s)
            py_sim.append(a)
            py_wall.append(b)
        rows.append(("paper run, simulation (s)", med(cli_sim), med(py_sim)))
        rows.append(("paper run, whole call / process (s)", med(cli_wall), med(py_wall)))

        builtin, custom = [], []
        law = lambda t, p, e: -1.0 * e.gradient  # noqa: E731 - the gradient law, gain 1
        for _ in range(args.rounds):
            builtin.append(timed(lambda: hovcov.simulate(s.positions, s.region, s.order, controller="gradient")))
            custom.append(timed(lambda: hovcov.simulate(s.positions, s.region, s.order, controller=law)))
        rows.append(("paper run, Python gradient law vs built-in (s)", med(builtin), med(custom)))

    print(f"| figure | C++ / built-in | Python | ratio |\n|---|---|---|---|")
    for name, ref, py in rows:
        print(f"| {name} | {ref:.4g} | {py:.4g} | {py / ref:.3f} |")


if __name__ == "__main__":
    main()
