# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes data/densities/plume_{0,1,2}.pgm: three 48 x 48 8-bit PGM (P5) frames of a synthetic
plume (an elongated blob over a faint background) drifting from the lower left to the upper right
of the unit square and spreading. Deterministic; run from the repository root. Used by
data/scenarios/plume_raster_sequence_order2.yaml (frames at t = 0, 6, 12)."""
import math

SIZE = 48
FRAMES = [((0.25, 0.3), 0.08), ((0.5, 0.55), 0.11), ((0.72, 0.72), 0.14)]  # centre, spread

for index, ((cx, cy), s) in enumerate(FRAMES):
    pixels = bytearray()
    for row in range(SIZE):
        y = 1.0 - (row + 0.5) / SIZE  # row 0 at the top
        for col in range(SIZE):
            x = (col + 0.5) / SIZE
            u, v = (x - cx + y - cy) / math.sqrt(2), (y - cy - (x - cx)) / math.sqrt(2)
            phi = 0.04 + 0.96 * math.exp(-0.5 * ((u / (1.6 * s)) ** 2 + (v / s) ** 2))
            pixels.append(round(255 * phi))
    with open(f"data/densities/plume_{index}.pgm", "wb") as f:
        f.write(b"P5\n%d %d\n255\n" % (SIZE, SIZE) + bytes(pixels))
