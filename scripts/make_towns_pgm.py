#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes data/densities/towns_64.pgm: a synthetic population raster (64x64, 8-bit ASCII PGM P2)
of a few towns of different sizes over a thin rural background, for the supermarket scenario.

Deterministic (no random numbers): the towns are fixed Gaussian bumps. Run from the repository
root: python3 scripts/make_towns_pgm.py
"""
import math
import os

SIZE = 64
MAXVAL = 255
# (x, y in [0,1] with y up, radius, peak population level 0..1)
TOWNS = [
    (0.28, 0.72, 0.10, 1.00),  # the city
    (0.70, 0.65, 0.07, 0.70),
    (0.62, 0.25, 0.08, 0.80),
    (0.20, 0.22, 0.05, 0.45),
    (0.86, 0.88, 0.04, 0.35),
]
RURAL = 0.03


def level(x, y):
    v = RURAL
    for tx, ty, r, peak in TOWNS:
        v += peak * math.exp(-((x - tx) ** 2 + (y - ty) ** 2) / (2 * r * r))
    return min(v, 1.0)


def main():
    out = os.path.join(os.path.dirname(__file__), "..", "data", "densities", "towns_64.pgm")
    lines = ["P2", "# synthetic population raster: five towns (scripts/make_towns_pgm.py)",
             f"{SIZE} {SIZE}", str(MAXVAL)]
    for row in range(SIZE):  # row 0 at the top (largest y)
        y = 1.0 - (row + 0.5) / SIZE
        values = [round(MAXVAL * level((col + 0.5) / SIZE, y)) for col in range(SIZE)]
        lines.append(" ".join(str(v) for v in values))
    with open(os.path.normpath(out), "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
