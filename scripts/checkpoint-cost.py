#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The cost of a run's checkpoints: paired runs of a scenario with the default checkpoints and
with checkpoints off (output.checkpoint every 10^8 steps and 10^9 s: only the start one is left),
alternating to share the machine's drift; reports the median simulate wall time (summary.json's
wall_seconds, the loop the checkpoints are written in) of each and the median of the pair ratios.

    scripts/checkpoint-cost.py build/release/hovcov-sim data/scenarios/paper_order2_50.yaml [PAIRS]
"""
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile


def wall(exe, scenario, out, extra):
    shutil.rmtree(out, ignore_errors=True)
    subprocess.run([exe, "run", scenario, "--quiet", "--out", out, "--set", "output.png=false", *extra], check=True)
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    return s["wall_seconds"], s["steps"]


def main():
    exe, scenario = sys.argv[1], sys.argv[2]
    pairs = int(sys.argv[3]) if len(sys.argv) > 3 else 9
    off = ["--set", "output.checkpoint={every: 100000000, seconds: 1.0e9}"]
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "run")
        on_t, off_t, ratios = [], [], []
        for i in range(pairs):
            order = [("on", []), ("off", off)] if i % 2 == 0 else [("off", off), ("on", [])]
            got = {}
            for name, extra in order:
                got[name], steps = wall(exe, scenario, out, extra)
            on_t.append(got["on"])
            off_t.append(got["off"])
            ratios.append(got["on"] / got["off"])
    print(f"{steps} steps, {pairs} pairs: with checkpoints median {statistics.median(on_t):.3f} s, "
          f"without {statistics.median(off_t):.3f} s, median ratio {statistics.median(ratios):.4f} "
          f"(overhead {100 * (statistics.median(ratios) - 1):+.1f}%)")


if __name__ == "__main__":
    main()
