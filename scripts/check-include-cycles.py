#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Reports include cycles among hovcov's own files (src/ and include/): follows every
#include "..." that resolves to one of them (relative to the including file, then include/)
and exits 1, printing the cycle, when a file reaches itself."""
import pathlib
import re
import sys

root = pathlib.Path(__file__).resolve().parent.parent
files = [p for d in ("src", "include") for p in (root / d).rglob("*") if p.suffix in (".hpp", ".cpp", ".h")]
include = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def targets(path):
    for name in include.findall(path.read_text(encoding="utf-8")):
        for base in (path.parent, root / "include"):
            candidate = (base / name).resolve()
            if candidate.is_file():
                yield candidate
                break


graph = {p.resolve(): list(targets(p)) for p in files}
state = {}  # 1: on the current path, 2: done


def visit(node, path):
    state[node] = 1
    for nxt in graph.get(node, []):
        if state.get(nxt) == 1:
            cycle = path[path.index(nxt):] + [nxt]
            print("include cycle: " + " -> ".join(str(p.relative_to(root)) for p in cycle), file=sys.stderr)
            sys.exit(1)
        if state.get(nxt) is None:
            visit(nxt, path + [nxt])
    state[node] = 2


for node in graph:
    if state.get(node) is None:
        visit(node, [node])
print(f"check-include-cycles: {len(graph)} files, no include cycle")
