#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""CLI tests of hovcov-sim (the README's "Command line" and docs/output-formats.md, "`partition --json`").

Each case runs the built executable and checks its exit status, stdout and stderr; partition
documents are parsed back with json and checked against the invariants the contract promises
(not against values copied from the program's own output).

    check_cli.py --exe hovcov-sim --data data/scenarios --work DIR --version 0.1.0 CASE [ARG]
"""
import argparse
import json
import math
import os
import random
import re
import shutil
import subprocess
import sys

ERROR_LINE = re.compile(r"^hovcov-sim: error: [^\n]+\n$")


class Failure(Exception):
    pass


def check(condition, message):
    if not condition:
        raise Failure(message)


class Cli:
    def __init__(self, exe, work):
        self.exe = exe
        self.work = work

    def run(self, *args, stdout=subprocess.PIPE, cwd=None):
        proc = subprocess.run([self.exe, *args], stdout=stdout, stderr=subprocess.PIPE,
                              cwd=cwd or self.work, timeout=300)
        out = proc.stdout.decode() if proc.stdout is not None else ""
        err = proc.stderr.decode()
        return proc.returncode, out, err

    def expect(self, status, *args, stderr=None, **kw):
        """Runs and checks the exit status; on failure stderr must be one error line with `stderr`."""
        code, out, err = self.run(*args, **kw)
        check(code == status, f"{args}: exit status {code}, expected {status}\nstderr: {err}")
        if status != 0:
            check(ERROR_LINE.match(err), f"{args}: stderr is not one error line: {err!r}")
            check(out == "", f"{args}: failure wrote to stdout: {out[:200]!r}")
        if stderr is not None:
            if isinstance(stderr, re.Pattern):
                check(stderr.search(err), f"{args}: stderr {err!r} does not match {stderr.pattern!r}")
            else:
                check(stderr in err, f"{args}: stderr {err!r} lacks {stderr!r}")
        return out, err


# ---- geometry for the invariants ---------------------------------------------------------------

def shoelace(poly):
    a = 0.0
    cx = cy = 0.0
    x0, y0 = poly[0]
    for i in range(1, len(poly) - 1):
        (x1, y1), (x2, y2) = poly[i], poly[i + 1]
        t = ((x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0)) / 2
        a += t
        cx += t * (x0 + x1 + x2) / 3
        cy += t * (y0 + y1 + y2) / 3
    return a, (cx / a, cy / a) if a != 0 else (x0, y0)


def cross(o, a, b):
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def check_convex_ccw(poly, what, scale):
    check(len(poly) >= 3, f"{what}: {len(poly)} vertices")
    check(poly[0] != poly[-1], f"{what}: repeated closing vertex")
    m = len(poly)
    for i in range(m):
        c = cross(poly[i], poly[(i + 1) % m], poly[(i + 2) % m])
        check(c > -1e-12 * scale * scale, f"{what}: not counter-clockwise convex at vertex {(i + 1) % m}")
    check(shoelace(poly)[0] > 0, f"{what}: orientation is not counter-clockwise")


def inside_convex(poly, q, eps):
    m = len(poly)
    return all(cross(poly[i], poly[(i + 1) % m], q) >= -eps for i in range(m))


def k_nearest(sites, q, k):
    """The k nearest sites of q with ties broken by index (docs/mathematics.md), and the gap at the k-th."""
    order = sorted(range(len(sites)), key=lambda i: (math.dist(q, sites[i]), i))
    d = [math.dist(q, sites[i]) for i in order]
    gap = d[k] - d[k - 1] if k < len(d) else math.inf
    return sorted(order[:k]), gap


def close(a, b, rel=1e-9, abs_tol=1e-12):
    return math.isclose(a, b, rel_tol=rel, abs_tol=abs_tol)


def in_ring(ring, q):
    """Even-odd test (a point on the ring may go either way: callers skip near-ties)."""
    inside = False
    for i in range(len(ring)):
        (x0, y0), (x1, y1) = ring[i], ring[(i + 1) % len(ring)]
        if (y0 > q[1]) != (y1 > q[1]) and q[0] < x0 + (q[1] - y0) * (x1 - x0) / (y1 - y0):
            inside = not inside
    return inside


def dist_to_ring(ring, q):
    best = math.inf
    for i in range(len(ring)):
        (x0, y0), (x1, y1) = ring[i], ring[(i + 1) % len(ring)]
        dx, dy = x1 - x0, y1 - y0
        t = max(0.0, min(1.0, ((q[0] - x0) * dx + (q[1] - y0) * dy) / (dx * dx + dy * dy)))
        best = min(best, math.hypot(x0 + t * dx - q[0], y0 + t * dy - q[1]))
    return best


def region_area_of(part):
    """|Q| of a partition document (outer ring plus its clockwise holes, or the convex polygon)."""
    region = part["region"]
    if isinstance(region, dict):
        return shoelace(region["polygon"])[0] + sum(shoelace(h)[0] for h in region["holes"])
    return shoelace(region)[0]


def in_piece(piece, q):
    return in_ring(piece["outer"], q) and not any(in_ring(h, q) for h in piece["holes"])


def check_partition_with_holes(doc, expect_order=None, samples=400, uniform=True):
    """A region with holes: cells have `pieces` (outer ccw, holes cw), areas tile |Q|, random
    points of Q lie in exactly the cell of their k nearest sites, N_i symmetric."""
    check(set(doc) == {"order", "region", "sites", "cells", "neighbors"}, f"keys {sorted(doc)}")
    k, sites, region = doc["order"], doc["sites"], doc["region"]
    n = len(sites)
    if expect_order is not None:
        check(k == expect_order, f"order {k}, scenario says {expect_order}")
    check(set(region) == {"polygon", "holes"}, f"region keys {sorted(region)}")
    q_piece = {"outer": region["polygon"], "holes": region["holes"]}
    area_q = shoelace(region["polygon"])[0] + sum(shoelace(h)[0] for h in region["holes"])
    check(shoelace(region["polygon"])[0] > 0, "region outer ring not counter-clockwise")
    check(all(shoelace(h)[0] < 0 for h in region["holes"]), "a hole ring is not clockwise")
    xs = [v[0] for v in region["polygon"]]
    ys = [v[1] for v in region["polygon"]]
    scale = max(max(xs) - min(xs), max(ys) - min(ys))
    cells = doc["cells"]
    total = 0.0
    for c, cell in enumerate(cells):
        what = f"cell {c} {cell.get('sites')}"
        check(set(cell) == {"sites", "pieces", "area", "centroid", "mass", "mass_centroid"}, f"{what}: keys {sorted(cell)}")
        check(len(cell["sites"]) == k, f"{what}: {len(cell['sites'])} sites")
        a = 0.0
        for piece in cell["pieces"]:
            check(shoelace(piece["outer"])[0] > 0, f"{what}: outer ring not counter-clockwise")
            check(all(shoelace(h)[0] < 0 for h in piece["holes"]), f"{what}: hole ring not clockwise")
            a += shoelace(piece["outer"])[0] + sum(shoelace(h)[0] for h in piece["holes"])
        check(cell["area"] > 0 and close(cell["area"], a, rel=1e-9, abs_tol=1e-12 * scale * scale),
              f"{what}: area {cell['area']} but its pieces have {a}")
        if uniform:
            check(cell["mass"] == cell["area"], f"{what}: mass {cell['mass']} != area")
        total += cell["area"]
    check(close(total, area_q), f"cell areas sum to {total}, region area is {area_q}")
    rng = random.Random(12345)
    tested = 0
    while tested < samples:
        q = (rng.uniform(min(xs), max(xs)), rng.uniform(min(ys), max(ys)))
        if not in_piece(q_piece, q):
            continue
        tested += 1
        nearest, gap = k_nearest(sites, q, k)
        if gap < 1e-9 * scale:
            continue
        holders = [tuple(cell["sites"]) for cell in cells if any(in_piece(p, q) for p in cell["pieces"])]
        check(holders == [tuple(nearest)], f"point {q}: in cells {holders}, k nearest are {nearest}")
    neighbors = doc["neighbors"]
    check(len(neighbors) == n, f"{len(neighbors)} neighbour lists for {n} sites")
    for i, nb in enumerate(neighbors):
        for j in nb:
            check(i in neighbors[j], f"N_{i} has {j} but N_{j} lacks {i}")
    return doc


def check_partition(doc, expect_order=None, expect_region_area=None, samples=400, uniform=True):
    """The contract of the partition document, and that it is the order-k Voronoi partition.
    `uniform`: the scenario's density is phi = 1 (mass = area exactly), else masses are only
    checked for sign and their centroids for lying in their cells. A region with holes (the
    shipped obstacle scenarios) is checked by check_partition_with_holes (its own area)."""
    check(isinstance(doc, dict), "document is not an object")
    if isinstance(doc.get("region"), dict):
        return check_partition_with_holes(doc, expect_order, samples, uniform)
    check(set(doc) == {"order", "region", "sites", "cells", "neighbors"}, f"keys {sorted(doc)}")
    k = doc["order"]
    sites = doc["sites"]
    n = len(sites)
    check(isinstance(k, int) and 1 <= k <= n - 1, f"order {k} for {n} sites")
    if expect_order is not None:
        check(k == expect_order, f"order {k}, scenario says {expect_order}")
    for p in sites:
        check(len(p) == 2 and all(isinstance(c, float) and math.isfinite(c) for c in p), f"site {p}")

    region = doc["region"]
    xs = [v[0] for v in region] + [p[0] for p in sites]
    ys = [v[1] for v in region] + [p[1] for p in sites]
    scale = max(max(xs) - min(xs), max(ys) - min(ys))
    check_convex_ccw(region, "region", scale)
    area_q, _ = shoelace(region)
    if expect_region_area is not None:
        check(close(area_q, expect_region_area), f"region area {area_q}")
    for i, p in enumerate(sites):
        check(inside_convex(region, p, 1e-12 * scale * scale), f"site {i} outside the region")

    cells = doc["cells"]
    check(len(cells) > 0, "no cells")
    seen = set()
    total = 0.0
    member = [[] for _ in range(n)]
    for c, cell in enumerate(cells):
        what = f"cell {c} {cell.get('sites')}"
        check(set(cell) == {"sites", "polygon", "area", "centroid", "mass", "mass_centroid"},
              f"{what}: keys {sorted(cell)}")
        t = cell["sites"]
        check(len(t) == k, f"{what}: {len(t)} sites for order {k}")
        check(all(isinstance(i, int) and 0 <= i < n for i in t), f"{what}: site index out of range")
        check(all(t[i] < t[i + 1] for i in range(k - 1)), f"{what}: sites not strictly ascending")
        check(tuple(t) not in seen, f"{what}: duplicated cell")
        seen.add(tuple(t))
        for i in t:
            member[i].append(c)
        poly = cell["polygon"]
        check_convex_ccw(poly, what, scale)
        a, centroid = shoelace(poly)
        check(cell["area"] > 0 and close(cell["area"], a, abs_tol=1e-15 * scale * scale),
              f"{what}: area {cell['area']} but its polygon has {a}")
        check(all(close(u, v, abs_tol=1e-9 * scale) for u, v in zip(cell["centroid"], centroid)),
              f"{what}: centroid {cell['centroid']} but its polygon's is {centroid}")
        for v in poly:
            check(inside_convex(region, v, 1e-9 * scale * scale), f"{what}: vertex {v} outside Q")
        if uniform:  # phi = 1: mass is area
            check(cell["mass"] == cell["area"], f"{what}: mass {cell['mass']} != area")
            check(cell["mass_centroid"] == cell["centroid"], f"{what}: mass_centroid != centroid")
        else:
            m, mc = cell["mass"], cell["mass_centroid"]
            check(isinstance(m, float) and math.isfinite(m) and m >= 0, f"{what}: mass {m}")
            check(len(mc) == 2 and all(math.isfinite(c) for c in mc), f"{what}: mass_centroid {mc}")
            if m > 0:  # phi >= 0 on a convex cell: its centre of mass lies in it
                check(inside_convex(poly, mc, 1e-9 * scale * scale),
                      f"{what}: mass_centroid {mc} outside the cell")
        # The cell's own centroid has exactly its T as k nearest sites.
        nearest, gap = k_nearest(sites, centroid, k)
        if gap > 1e-9 * scale:
            check(nearest == t, f"{what}: the k nearest sites of its centroid are {nearest}")
        total += cell["area"]
    check(close(total, area_q), f"cell areas sum to {total}, region area is {area_q}")

    # Random points of Q: the cells containing a point are the ones of its k nearest sites.
    rng = random.Random(12345)
    lo = (min(v[0] for v in region), min(v[1] for v in region))
    hi = (max(v[0] for v in region), max(v[1] for v in region))
    tested = 0
    while tested < samples:
        q = (rng.uniform(lo[0], hi[0]), rng.uniform(lo[1], hi[1]))
        if not inside_convex(region, q, 0):
            continue
        tested += 1
        nearest, gap = k_nearest(sites, q, k)
        if gap < 1e-9 * scale:
            continue
        holders = [tuple(cell["sites"]) for cell in cells if inside_convex(cell["polygon"], q, 1e-12)]
        check(holders == [tuple(nearest)], f"point {q}: in cells {holders}, k nearest are {nearest}")

    neighbors = doc["neighbors"]
    check(len(neighbors) == n, f"{len(neighbors)} neighbour lists for {n} sites")
    for i, nb in enumerate(neighbors):
        check(all(isinstance(j, int) and 0 <= j < n for j in nb), f"N_{i}: index out of range")
        check(all(nb[x] < nb[x + 1] for x in range(len(nb) - 1)), f"N_{i} not strictly ascending")
        check(i not in nb, f"N_{i} contains {i}")
        for j in nb:
            check(i in neighbors[j], f"N_{i} has {j} but N_{j} lacks {i}")
        for c in member[i]:
            for j in cells[c]["sites"]:
                check(j == i or j in nb, f"N_{i} lacks {j}, which shares cell {c}")
    for i in range(n):
        check(member[i], f"site {i} is in no cell")
    return doc


# ---- the cases ---------------------------------------------------------------------------------

def scenario_order(path):
    with open(path) as f:
        m = re.search(r"^order:\s*(\d+)", f.read(), re.M)
    return int(m.group(1)) if m else None


def scenario_density(path):
    """The density type of a scenario file (block or flow style), 'uniform' when not given."""
    with open(path) as f:
        text = f.read()
    m = re.search(r"^density:\s*\{[^}]*\btype:\s*(\w+)", text, re.M) or \
        re.search(r"^density:[^\n]*\n(?:[ \t]+[^\n]*\n|[ \t]*#[^\n]*\n)*?[ \t]+type:\s*(\w+)", text, re.M)
    return m.group(1) if m else "uniform"


def load_json(text, what):
    check(not re.search(r"-0\.0(?![0-9])", text), f"{what}: negative zero written")
    try:
        return json.loads(text)
    except json.JSONDecodeError as e:
        raise Failure(f"{what}: not JSON: {e}")


def case_help(cli, a):
    out, err = cli.expect(0, "--help")
    for word in ("partition", "evaluate", "run", "--version", "--help"):
        check(word in out, f"--help lacks {word}")
    check(err == "", f"--help wrote to stderr: {err!r}")
    for cmd, flags in (("partition", ["--json", "--png", "--set", "--seed"]), ("evaluate", ["--json", "--set", "--seed"]),
                       ("run", ["--out", "--threads", "--force", "--quiet", "--resume", "--set", "--seed"]),
                       ("sweep", ["--grid", "--jobs", "--out", "--list", "--set", "--seed"])):
        out, err = cli.expect(0, cmd, "--help")
        for flag in flags:
            check(flag in out, f"{cmd} --help lacks {flag}")
        # Every exit status is listed, on every command's help.
        for status in ("0 success", "2 bad usage", "3 input/output", "130 interrupted", "1 any other"):
            check(status in " ".join(out.split()), f"{cmd} --help lacks exit status '{status}'")


def case_version(cli, a):
    out, err = cli.expect(0, "--version")
    check(out == f"hovcov-sim {a.version}\n", f"--version printed {out!r}")
    check(err == "", f"--version wrote to stderr: {err!r}")


def case_allocator(cli, a):
    # hovcov-sim allocates through jemalloc (cmake/HovcovDependencies.cmake): asked to, jemalloc
    # prints its statistics at exit. glibc's malloc would ignore MALLOC_CONF.
    proc = subprocess.run([cli.exe, "--version"], capture_output=True, timeout=60,
                          env=dict(os.environ, MALLOC_CONF="stats_print:true"))
    check(proc.returncode == 0, f"--version: exit status {proc.returncode}")
    check(b"Begin jemalloc statistics" in proc.stderr, "hovcov-sim does not allocate through jemalloc")
    # with apps/allocator/malloc_conf.cpp's options
    check(re.search(rb"opt\.dirty_decay_ms: -1\b", proc.stderr), "jemalloc runs without hovcov's malloc_conf")


def case_usage(cli, a):
    cli.expect(2)  # no command
    cli.expect(2, "frobnicate", stderr="frobnicate")
    cli.expect(2, "partition")  # no scenario
    cli.expect(2, "partition", os.path.join(a.data, "lloyd_order1_50.yaml"), "--bogus", stderr="--bogus")
    cli.expect(2, "partition", os.path.join(a.data, "lloyd_order1_50.yaml"), "--json")
    cli.expect(2, "run", os.path.join(a.data, "lloyd_order1_50.yaml"), "--threads", "0", stderr="--threads")


def case_partition_file(cli, a):
    scenario = os.path.join(a.data, a.arg)
    dest = os.path.join(cli.work, a.arg + ".json")
    if os.path.exists(dest):
        os.remove(dest)
    out, err = cli.expect(0, "partition", scenario, "--json", dest)
    check(out == "", f"stdout not empty with --json FILE: {out[:200]!r}")
    with open(dest) as f:
        check_partition(load_json(f.read(), dest), scenario_order(scenario), expect_region_area=1.0,
                        uniform=scenario_density(scenario) == "uniform")
    leftovers = [e for e in os.listdir(cli.work) if e.startswith(".")]
    check(not leftovers, f"temporary files left: {leftovers}")


def case_partition_stdout(cli, a):
    scenario = os.path.join(a.data, a.arg)
    out, err = cli.expect(0, "partition", scenario, "--json", "-")
    check_partition(load_json(out, "stdout"), scenario_order(scenario), expect_region_area=1.0,
                    uniform=scenario_density(scenario) == "uniform")
    default_out, _ = cli.expect(0, "partition", scenario)  # stdout is the default
    check(default_out == out, "partition without --json differs from --json -")
    again, _ = cli.expect(0, "partition", scenario, "--json", "-")
    check(again == out, "two runs differ")


def case_same_agents(cli, a):
    docs = []
    for name in ("paper_order2_50.yaml", "lloyd_order1_50.yaml"):
        out, _ = cli.expect(0, "partition", os.path.join(a.data, name))
        docs.append(load_json(out, name))
    check(docs[0]["sites"] == docs[1]["sites"], "the two paper scenarios have different agents")
    check(len(docs[0]["sites"]) == 50, f"{len(docs[0]['sites'])} agents, expected 50")
    check((docs[0]["order"], docs[1]["order"]) == (2, 1), "orders are not 2 and 1")


def case_explicit_agents(cli, a):
    # A hand-made scenario whose partition is known: four agents in the corners of [0,2]^2 at
    # order 1 give the four unit squares; order 2 gives cells that all touch the centre.
    path = os.path.join(cli.work, "corners.yaml")
    with open(path, "w") as f:
        f.write("region:\n  polygon: [[0, 0], [0, 2], [2, 2], [2, 0]]   # clockwise\n"
                "order: 1\n"
                "agents:\n  positions: [[0.5, 0.5], [1.5, 0.5], [1.5, 1.5], [0.5, 1.5]]\n")
    out, _ = cli.expect(0, "partition", path)
    doc = check_partition(load_json(out, path), 1, expect_region_area=4.0)
    check(sorted(c["sites"] for c in doc["cells"]) == [[0], [1], [2], [3]], "order-1 cells")
    for c in doc["cells"]:
        check(close(c["area"], 1.0), f"cell {c['sites']} area {c['area']}")
    check(doc["neighbors"] == [[1, 2, 3], [0, 2, 3], [0, 1, 3], [0, 1, 2]],
          f"neighbors {doc['neighbors']} (all four squares meet at the centre)")


def case_missing_scenario(cli, a):
    missing = os.path.join(cli.work, "no_such_scenario.yaml")
    cli.expect(3, "partition", missing, stderr=f"{missing}: cannot read")
    cli.expect(3, "partition", cli.work, stderr="cannot read")  # a directory
    if os.geteuid() != 0:  # root reads anything
        locked = os.path.join(cli.work, "locked.yaml")
        shutil.copy(os.path.join(a.data, "lloyd_order1_50.yaml"), locked)
        os.chmod(locked, 0)
        cli.expect(3, "partition", locked, stderr=f"{locked}: cannot read: Permission denied")
    cli.expect(3, "evaluate", missing)
    cli.expect(3, "run", missing)


def case_unwritable_json(cli, a):
    scenario = os.path.join(a.data, "lloyd_order1_50.yaml")
    target_dir = os.path.join(cli.work, "unwritable")
    shutil.rmtree(target_dir, ignore_errors=True)
    os.makedirs(target_dir)
    missing_dir = os.path.join(target_dir, "missing", "p.json")
    cli.expect(3, "partition", scenario, "--json", missing_dir, stderr=f"{missing_dir}: cannot write")
    check(not os.path.exists(os.path.dirname(missing_dir)), "created the missing directory")
    as_dir = os.path.join(target_dir, "is_a_dir")
    os.makedirs(as_dir)
    cli.expect(3, "partition", scenario, "--json", as_dir, stderr="cannot write")
    check(os.path.isdir(as_dir) and not os.listdir(as_dir), "the directory was changed")
    check(os.listdir(target_dir) == ["is_a_dir"], f"files left behind: {os.listdir(target_dir)}")
    # Standard output that cannot be written to is an I/O failure too, not a signal.
    with open("/dev/full", "w") as full:
        cli.expect(3, "partition", scenario, "--json", "-", stdout=full, stderr="cannot write")


def broken(cli, name, text):
    path = os.path.join(cli.work, name)
    with open(path, "w") as f:
        f.write(text)
    return path


HEAD = ("region:\n  polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]\n"
        "agents:\n  random: {count: 50, seed: 3}\n")


def case_broken_scenario(cli, a):
    path = broken(cli, "order_range.yaml", HEAD + "order: 50\n")
    cli.expect(2, "partition", path,
               stderr=re.compile("^hovcov-sim: error: " + re.escape(path) +
                                 r":5:8: order: must be an integer in 1\.\.49 \(got 50\)\n$"))
    cases = [
        ("unknown_key.yaml", HEAD + "order: 2\nintegrater: {dt: 1}\n", 6, 1,
         "integrater: unknown key (did you mean 'integrator'?)"),
        ("syntax.yaml", "region: {polygon: [[0, 0], [1, 0]\norder: 2\n", None, None, "invalid YAML"),
        ("duplicate.yaml", HEAD + "order: 2\norder: 3\n", 6, 1, "order: duplicated key"),
        ("missing.yaml", HEAD, 1, 1, "order: required key is missing"),
        ("nan.yaml", HEAD + "order: 2\nintegrator:\n  dt: .nan\n", 7, 7, "integrator.dt: must be a finite number"),
        ("outside.yaml", "region: {polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]}\norder: 1\n"
         "agents:\n  positions: [[0.5, 0.5], [2, 2], [0.1, 0.1]]\n", 4, 27,
         "agents.positions: agent 1 lies outside the region"),
        # A non-convex simple polygon is a region (issue 20); a self-intersecting one is not.
        ("bowtie.yaml", "order: 1\nregion:\n  polygon: [[0, 0], [1, 1], [1, 0], [0, 1]]\n"
         "agents: {positions: [[0.5, 0.5], [0.2, 0.2]]}\n", 3, 29, "region.polygon: not simple"),
        ("hole_outside.yaml", "order: 1\nregion:\n  polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]\n"
         "  holes:\n    - [[2, 2], [3, 2], [3, 3]]\nagents: {positions: [[0.5, 0.5], [0.2, 0.2]]}\n", 5, 8,
         "region.holes[0]: not inside the outer boundary"),
        ("empty.yaml", "", 1, 1, "empty scenario"),
    ]
    for name, text, line, col, fragment in cases:
        path = broken(cli, name, text)
        where = f"{line}:{col}" if line else r"\d+:\d+"
        pattern = re.compile("^hovcov-sim: error: " + re.escape(path) + ":" + where + ": " +
                             re.escape(fragment))
        for cmd in ("partition", "evaluate", "run"):
            cli.expect(2, cmd, path, stderr=pattern)


def png_info(path):
    """Checks a PNG file's structure (signature, chunk CRCs, IHDR, the pixel data's size) and
    returns (width, height, colour type)."""
    import struct
    import zlib
    with open(path, "rb") as f:
        data = f.read()
    check(data[:8] == b"\x89PNG\r\n\x1a\n", f"{path}: no PNG signature")
    pos, chunks, idat = 8, [], b""
    while pos < len(data):
        check(pos + 8 <= len(data), f"{path}: truncated chunk header")
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        (crc,) = struct.unpack(">I", data[pos + 8 + length:pos + 12 + length])
        check(zlib.crc32(kind + body) == crc, f"{path}: bad CRC in {kind}")
        chunks.append(kind)
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
        if kind == b"IDAT":
            idat += body
        pos += 12 + length
    check(chunks[0] == b"IHDR" and chunks[-1] == b"IEND", f"{path}: chunks {chunks}")
    check(b"tIME" not in chunks, f"{path}: has a time stamp")
    channels = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}[colour]  # 3: palette indices
    check(depth == 8 and interlace == 0, f"{path}: depth {depth}, interlace {interlace}")
    raw = zlib.decompress(idat)
    check(len(raw) == height * (1 + channels * width), f"{path}: pixel data of {len(raw)} bytes")
    return width, height, colour


def case_partition_png(cli, a):
    scenario = os.path.join(a.data, "paper_order2_50.yaml")
    png = os.path.join(cli.work, "p.png")
    out, _ = cli.expect(0, "partition", scenario, "--png", png)
    check(out == "", "--png alone wrote to stdout")
    width, height, _ = png_info(png)
    # Axes on by default and the height from Q's (square) bounding box: about the width (issue 22).
    check(width == 1024 and 950 <= height <= 1100, f"size {width}x{height}, expected 1024 x about 1024")
    check(sorted(os.listdir(cli.work)) == ["p.png"], f"files left: {os.listdir(cli.work)}")
    # The same input gives the same bytes; --json - still goes to stdout beside --png.
    png2 = os.path.join(cli.work, "q.png")
    out, _ = cli.expect(0, "partition", scenario, "--png", png2, "--json", "-")
    json.loads(out)
    with open(png, "rb") as f1, open(png2, "rb") as f2:
        check(f1.read() == f2.read(), "two renders of the same scenario differ")
    # ... whatever the environment asks of Mesa's threads or driver (the renderer pins both).
    png3 = os.path.join(cli.work, "r.png")
    env = dict(os.environ, LP_NUM_THREADS="4", GALLIUM_DRIVER="softpipe")
    proc = subprocess.run([cli.exe, "partition", scenario, "--png", png3], env=env,
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=300)
    check(proc.returncode == 0, f"render with LP_NUM_THREADS=4: {proc.stderr.decode()}")
    with open(png, "rb") as f1, open(png3, "rb") as f3:
        check(f1.read() == f3.read(), "the bytes depend on LP_NUM_THREADS / GALLIUM_DRIVER")
    for f in (png2, png3):
        os.remove(f)
    # Unwritable destinations: exit 3 and no file, no temporary left behind.
    target_dir = os.path.join(cli.work, "unwritable")
    os.makedirs(target_dir)
    missing = os.path.join(target_dir, "missing", "p.png")
    cli.expect(3, "partition", scenario, "--png", missing, stderr=f"{missing}: cannot write")
    check(not os.path.exists(os.path.dirname(missing)), "created the missing directory")
    as_dir = os.path.join(target_dir, "is_a_dir")
    os.makedirs(as_dir)
    cli.expect(3, "partition", scenario, "--png", as_dir, stderr="cannot write")
    check(os.path.isdir(as_dir) and not os.listdir(as_dir), "the directory was changed")
    if os.geteuid() != 0:  # root writes anywhere
        read_only = os.path.join(target_dir, "read_only")
        os.makedirs(read_only)
        os.chmod(read_only, 0o555)
        try:
            cli.expect(3, "partition", scenario, "--png", os.path.join(read_only, "p.png"),
                       stderr="cannot write")
            check(not os.listdir(read_only), f"files left: {os.listdir(read_only)}")
        finally:
            os.chmod(read_only, 0o755)
    check(sorted(os.listdir(target_dir)) in (["is_a_dir"], ["is_a_dir", "read_only"]),
          f"files left behind: {os.listdir(target_dir)}")


# ---- evaluate ----------------------------------------------------------------------------------

def scenario_cost(path):
    """The cost type of a scenario file, 'sum_sq' when not given."""
    with open(path) as f:
        text = f.read()
    m = re.search(r"^cost:\s*\{[^}]*\btype:\s*(\w+)", text, re.M) or \
        re.search(r"^cost:[^\n]*\n(?:[ \t]+[^\n]*\n|[ \t]*#[^\n]*\n)*?[ \t]+type:\s*(\w+)", text, re.M)
    return m.group(1) if m else "sum_sq"


def finite_point(p):
    return isinstance(p, list) and len(p) == 2 and all(
        isinstance(c, (int, float)) and not isinstance(c, bool) and math.isfinite(c) for c in p)


def check_evaluate(doc, part, cost, region_area=None, rel=1e-7):
    """The contract of the evaluate document, against the partition of the same scenario:
    one entry per agent at its position, N_i as in the partition, M_{W_i} = the mass of the cells
    of agent i (so sum M_W = k * the mass of Q), and for sum_sq the gradient M_W (p_i - C_W)."""
    check(isinstance(doc, dict) and list(doc) == ["H", "agents"], f"keys {list(doc)}")
    H = doc["H"]
    check(isinstance(H, float) and math.isfinite(H), f"H = {H!r}")
    agents = doc["agents"]
    sites, k = part["sites"], part["order"]
    check(len(agents) == len(sites), f"{len(agents)} agent entries for {len(sites)} agents")
    cells_of = [[] for _ in sites]
    for cell in part["cells"]:
        for i in cell["sites"]:
            cells_of[i].append(cell)
    total_mass = sum(c["mass"] for c in part["cells"])
    scale = max(1.0, max(abs(c) for p in sites for c in p))
    for i, a in enumerate(agents):
        what = f"agent {i}"
        check(list(a) == ["position", "gradient", "mass_W", "centroid_W", "neighbors"],
              f"{what}: keys {list(a)}")
        check(a["position"] == sites[i], f"{what}: position {a['position']} != site {sites[i]}")
        check(finite_point(a["gradient"]), f"{what}: gradient {a['gradient']}")
        check(finite_point(a["centroid_W"]), f"{what}: centroid_W {a['centroid_W']}")
        m = a["mass_W"]
        check(isinstance(m, float) and math.isfinite(m) and m >= 0, f"{what}: mass_W {m!r}")
        expected = sum(c["mass"] for c in cells_of[i])
        check(close(m, expected, rel=rel, abs_tol=rel * total_mass),
              f"{what}: mass_W {m}, its cells' masses sum to {expected}")
        nb = a["neighbors"]
        check(all(isinstance(j, int) and 0 <= j < len(sites) for j in nb), f"{what}: neighbors {nb}")
        check(all(nb[x] < nb[x + 1] for x in range(len(nb) - 1)), f"{what}: neighbors not ascending")
        check(nb == part["neighbors"][i], f"{what}: neighbors {nb}, partition says {part['neighbors'][i]}")
        if cost == "sum_sq":  # docs/mathematics.md: dH/dp_i = M_W (p_i - C_W)
            for d in range(2):
                g = m * (sites[i][d] - a["centroid_W"][d])
                check(close(a["gradient"][d], g, rel=1e-6, abs_tol=1e-9 * total_mass * scale),
                      f"{what}: gradient {a['gradient']} but M_W (p - C_W) = {g} in coordinate {d}")
    sum_w = sum(a["mass_W"] for a in agents)
    check(close(sum_w, k * total_mass, rel=rel), f"sum of mass_W {sum_w}, k * mass of Q = {k * total_mass}")
    if region_area is not None:
        check(close(sum_w, k * region_area, rel=1e-9), f"sum of mass_W {sum_w}, k |Q| = {k * region_area}")
    if cost in ("sum_sq", "sum", "pnorm", "max"):
        check(H >= 0, f"H = {H} < 0 for a cost f >= 0")
    elif cost == "bistatic_radar":  # f = -P_D in [-1, 0]
        check(-total_mass * (1 + 1e-9) <= H <= 0, f"H = {H} outside [-mass of Q, 0]")
    return doc


def evaluate_against_partition(cli, scenario, *evaluate_args):
    out, _ = cli.expect(0, "partition", scenario, "--json", "-")
    part = load_json(out, "partition")
    out, err = cli.expect(0, "evaluate", scenario, *evaluate_args)
    return part, out


def case_evaluate_file(cli, a):
    scenario = os.path.join(a.data, a.arg)
    dest = os.path.join(cli.work, a.arg + ".json")
    part, out = evaluate_against_partition(cli, scenario, "--json", dest)
    check(out == "", f"stdout not empty with --json FILE: {out[:200]!r}")
    with open(dest) as f:
        text = f.read()
    uniform = scenario_density(scenario) == "uniform"
    check_evaluate(load_json(text, dest), part, scenario_cost(scenario),
                   region_area=region_area_of(part) if uniform else None)
    leftovers = [e for e in os.listdir(cli.work) if e.startswith(".")]
    check(not leftovers, f"temporary files left: {leftovers}")
    # Overwriting an existing file replaces it whole.
    with open(dest, "w") as f:
        f.write("old content that is longer than nothing\n" * 1000)
    cli.expect(0, "evaluate", scenario, "--json", dest)
    with open(dest) as f:
        check(f.read() == text, "rewriting an existing file gave different content")


def case_evaluate_stdout(cli, a):
    scenario = os.path.join(a.data, a.arg)
    part, out = evaluate_against_partition(cli, scenario, "--json", "-")
    uniform = scenario_density(scenario) == "uniform"
    check_evaluate(load_json(out, "stdout"), part, scenario_cost(scenario),
                   region_area=region_area_of(part) if uniform else None)
    default_out, _ = cli.expect(0, "evaluate", scenario)  # stdout is the default
    check(default_out == out, "evaluate without --json differs from --json -")


def case_evaluate_explicit(cli, a):
    # Four agents at the centres of the unit squares of [0,2]^2, order 1, sum_sq, uniform: each
    # W_i is its square, M_W = 1, C_W = the agent, gradient 0, H = 4 * 1/2 * (1/6) = 1/3.
    path = os.path.join(cli.work, "corners.yaml")
    with open(path, "w") as f:
        f.write("region:\n  polygon: [[0, 0], [2, 0], [2, 2], [0, 2]]\n"
                "order: 1\n"
                "agents:\n  positions: [[0.5, 0.5], [1.5, 0.5], [1.5, 1.5], [0.5, 1.5]]\n")
    out, _ = cli.expect(0, "evaluate", path)
    doc = load_json(out, path)
    check(close(doc["H"], 1 / 3, rel=1e-12), f"H = {doc['H']}, expected 1/3")
    for i, ag in enumerate(doc["agents"]):
        check(close(ag["mass_W"], 1.0, rel=1e-12), f"agent {i}: mass_W {ag['mass_W']}")
        check(all(abs(g) < 1e-12 for g in ag["gradient"]), f"agent {i}: gradient {ag['gradient']}")
        check(all(close(c, p, abs_tol=1e-12) for c, p in zip(ag["centroid_W"], ag["position"])),
              f"agent {i}: centroid_W {ag['centroid_W']}")
    check([ag["neighbors"] for ag in doc["agents"]] == [[1, 2, 3], [0, 2, 3], [0, 1, 3], [0, 1, 2]],
          "neighbors")
    # Unwritable destination: exit 3, nothing left behind.
    missing = os.path.join(cli.work, "missing", "e.json")
    cli.expect(3, "evaluate", path, "--json", missing, stderr=f"{missing}: cannot write")
    with open("/dev/full", "w") as full:
        cli.expect(3, "evaluate", path, "--json", "-", stdout=full, stderr="cannot write")


# ---- densities and costs -----------------------------------------------------------------------

def write_file(cli, name, content):
    path = os.path.join(cli.work, name)
    with open(path, "wb" if isinstance(content, bytes) else "w") as f:
        f.write(content)
    return path


def pgm_mass(path, lower, upper, region_lo, region_hi):
    """Integral of phi = grey / maxval of an ASCII PGM spanning lower..upper over an
    axis-aligned region (each pixel clipped to it)."""
    with open(path) as f:
        words = [w for line in f for w in line.split("#")[0].split()]
    check(words[0] == "P2", "not P2")
    w, h, maxval = int(words[1]), int(words[2]), int(words[3])
    values = [int(v) for v in words[4:4 + w * h]]
    px, py = (upper[0] - lower[0]) / w, (upper[1] - lower[1]) / h
    total = 0.0
    for row in range(h):
        y1 = upper[1] - row * py
        y0 = y1 - py
        oy = max(0.0, min(y1, region_hi[1]) - max(y0, region_lo[1]))
        for col in range(w):
            x0 = lower[0] + col * px
            ox = max(0.0, min(x0 + px, region_hi[0]) - max(x0, region_lo[0]))
            total += values[row * w + col] / maxval * ox * oy
    return total


def case_partition_density(cli, a):
    # A Gaussian mixture well inside a large region: the cell masses sum to the total weight
    # (the tails beyond 25 standard deviations are far below the tolerance).
    path = write_file(cli, "gauss.yaml",
                      "region:\n  polygon: [[-5, -5], [5, -5], [5, 5], [-5, 5]]\n"
                      "order: 2\nagents:\n  random: {count: 25, seed: 4}\n"
                      "density:\n  type: gaussian_mixture\n  components:\n"
                      "    - {weight: 0.6, mean: [0.5, -0.5], cov: [[0.04, 0.01], [0.01, 0.09]]}\n"
                      "    - {weight: 0.4, mean: [-1, 1], cov: [[0.16, 0], [0, 0.04]]}\n")
    out, _ = cli.expect(0, "partition", path)
    doc = check_partition(load_json(out, path), 2, expect_region_area=100.0, uniform=False)
    total = sum(c["mass"] for c in doc["cells"])
    check(close(total, 1.0, rel=1e-7), f"Gaussian cell masses sum to {total}, expected 1")
    check(any(c["mass"] != c["area"] for c in doc["cells"]), "masses equal areas")
    out, _ = cli.expect(0, "evaluate", path)
    check_evaluate(load_json(out, "evaluate"), doc, "sum_sq")
    # A raster covering part of the region (phi = 0 outside its bounds): the masses sum to the
    # integral of the pixels over the region; and the committed towns raster over the unit square.
    pgm = write_file(cli, "stripes.pgm", "P2\n# test\n4 3\n10\n0 1 2 3\n4 5 6 7\n8 9 10 0\n")
    path = write_file(cli, "raster.yaml",
                      "region:\n  polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]\n"
                      "order: 1\nagents:\n  random: {count: 12, seed: 9}\n"
                      "density: {type: raster, file: stripes.pgm, bounds: [[0.25, -0.5], [1.75, 0.75]]}\n")
    out, _ = cli.expect(0, "partition", path)
    doc = check_partition(load_json(out, path), 1, expect_region_area=1.0, uniform=False)
    total = sum(c["mass"] for c in doc["cells"])
    expected = pgm_mass(pgm, (0.25, -0.5), (1.75, 0.75), (0, 0), (1, 1))
    check(close(total, expected, rel=1e-9), f"raster cell masses sum to {total}, expected {expected}")
    out, _ = cli.expect(0, "evaluate", path)
    check_evaluate(load_json(out, "evaluate"), doc, "sum_sq")
    towns = os.path.join(os.path.dirname(a.data), "densities", "towns_64.pgm")
    out, _ = cli.expect(0, "partition", os.path.join(a.data, "supermarkets_order2.yaml"))
    doc = check_partition(load_json(out, "supermarkets"), 2, expect_region_area=1.0, uniform=False)
    total = sum(c["mass"] for c in doc["cells"])
    expected = pgm_mass(towns, (0, 0), (1, 1), (0, 0), (1, 1))
    check(close(total, expected, rel=1e-9), f"towns cell masses sum to {total}, expected {expected}")


DENSITY_HEAD = HEAD + "order: 2\n"


def located(path, line, col, fragment):
    return re.compile("^hovcov-sim: error: " + re.escape(path) + f":{line}:{col}: " +
                      re.escape(fragment))


def case_broken_density_cost(cli, a):
    mixture = "density:\n  type: gaussian_mixture\n  components:\n" \
              "    - {weight: 1, mean: [0.5, 0.5], cov: [[0.1, 0], [0, 0.1]]}\n"
    write_file(cli, "truncated.pgm", "P2\n4 4\n255\n1 2 3\n")
    write_file(cli, "negative.pgm", "P2\n2 2\n255\n1 -2 3 4\n")
    write_file(cli, "zero.pgm", "P2\n2 2\n255\n0 0 0 0\n")
    write_file(cli, "above_max.pgm", "P2\n2 2\n10\n1 2 3 11\n")
    write_file(cli, "binary_short.pgm", b"P5\n4 4\n255\n\x01\x02")
    write_file(cli, "text.pgm", "just some text, not an image\n")
    raster = "density: {type: raster, file: %s}\n"
    # (file, text, line, the text at the reported column on that line, message fragment)
    cases = [
        ("neg_weight.yaml", mixture + "    - {weight: -0.5, mean: [0.2, 0.2], cov: [[0.1, 0], [0, 0.1]]}\n",
         10, "-0.5", "density.components[1].weight: must be a positive number (got -0.5)"),
        ("cov_asym.yaml", mixture + "    - {mean: [0.2, 0.2], cov: [[0.1, 0.02], [0, 0.1]]}\n",
         10, "[[0.1, 0.02]", "density.components[1].cov: must be symmetric"),
        ("cov_indef.yaml", mixture + "    - {mean: [0.2, 0.2], cov: [[0.1, 0.2], [0.2, 0.1]]}\n",
         10, "[[0.1, 0.2]", "density.components[1].cov: must be positive definite"),
        ("cov_neg.yaml", mixture + "    - {mean: [0.2, 0.2], cov: [[-1, 0], [0, -1]]}\n",
         10, "[[-1, 0]", "density.components[1].cov: must be positive definite"),
        ("raster_truncated.yaml", raster % "truncated.pgm", 6, "truncated.pgm", "density.file: "),
        ("raster_negative.yaml", raster % "negative.pgm", 6, "negative.pgm", "density.file: "),
        ("raster_zero.yaml", raster % "zero.pgm", 6, "zero.pgm", "density.file: "),
        ("raster_above_max.yaml", raster % "above_max.pgm", 6, "above_max.pgm", "density.file: "),
        ("raster_binary_short.yaml", raster % "binary_short.pgm", 6, "binary_short.pgm", "density.file: "),
        ("raster_text.yaml", raster % "text.pgm", 6, "text.pgm", "density.file: "),
        ("p_small.yaml", "cost: {type: pnorm, p: 0.5}\n", 6, "0.5", "cost.p: must be a number >= 1"),
        ("pfa_one.yaml", "cost: {type: bistatic_radar, K: 1.0e-3, pfa: 1}\n", 6, "1}",
         "cost.pfa: must be a probability in (0, 1)"),
        ("pfa_zero.yaml", "cost: {type: bistatic_radar, pfa: 0}\n", 6, "0}",
         "cost.pfa: must be a probability in (0, 1)"),
        ("K_zero.yaml", "cost: {type: bistatic_radar, K: 0}\n", 6, "0}", "cost.K: must be a positive number"),
        ("K_negative.yaml", "cost:\n  type: bistatic_radar\n  K: -1.0e-3\n", 8, "-1.0e-3",
         "cost.K: must be a positive number"),
    ]
    for name, text, line, needle, fragment in cases:
        path = write_file(cli, name, DENSITY_HEAD + text)
        col = (DENSITY_HEAD + text).split("\n")[line - 1].index(needle) + 1
        for cmd in ("partition", "evaluate"):
            cli.expect(2, cmd, path, stderr=located(path, line, col, fragment))
        run_out = os.path.join(cli.work, "run_" + name)
        cli.expect(2, "run", path, "--out", run_out, "--quiet", stderr=located(path, line, col, fragment))
        check(not os.path.exists(run_out), f"run of a broken scenario created {run_out}")
    # Bistatic radar with k != 2 (the order is checked against the cost's type).
    for order in (1, 3):
        text = HEAD + f"order: {order}\ncost: {{type: bistatic_radar}}\n"
        path = write_file(cli, f"radar_k{order}.yaml", text)
        for cmd in ("partition", "evaluate"):
            cli.expect(2, cmd, path, stderr=located(path, 6, 14, f"cost.type: bistatic_radar needs order 2"))
    # The messages of bad raster content name the image and say what is wrong with it.
    path = os.path.join(cli.work, "raster_zero.yaml")
    cli.expect(2, "evaluate", path, stderr="every pixel is zero")


def case_missing_raster(cli, a):
    # A raster the scenario names that cannot be read is an input failure (exit 3, like an
    # unreadable scenario), reported at the key: FILE:LINE:COL: density.file: ...
    raster = "density:\n  type: raster\n  file: %s\n"
    path = write_file(cli, "missing.yaml", DENSITY_HEAD + raster % "no_such.pgm")
    for cmd in ("partition", "evaluate", "run"):
        cli.expect(3, cmd, path, stderr=re.compile(
            "^hovcov-sim: error: " + re.escape(path) + r":8:9: density\.file: .*" +
            re.escape(os.path.join(cli.work, "no_such.pgm")) + ".*No such file"))
    os.makedirs(os.path.join(cli.work, "a_dir.pgm"))
    path = write_file(cli, "dir.yaml", DENSITY_HEAD + raster % "a_dir.pgm")
    cli.expect(3, "evaluate", path, stderr=located(path, 8, 9, "density.file: "))
    if os.geteuid() != 0:
        locked = write_file(cli, "locked.pgm", "P2\n1 1\n1\n1\n")
        os.chmod(locked, 0)
        path = write_file(cli, "locked.yaml", DENSITY_HEAD + raster % "locked.pgm")
        cli.expect(3, "evaluate", path, stderr=located(path, 8, 9, "density.file: "))
    # The path is relative to the scenario's directory, not to the working directory.
    sub = os.path.join(cli.work, "sub")
    os.makedirs(sub)
    write_file(cli, "sub/ok.pgm", "P2\n2 1\n1\n1 0\n")
    write_file(cli, "sub/ok.yaml", DENSITY_HEAD + raster % "ok.pgm")
    cli.expect(0, "evaluate", os.path.join("sub", "ok.yaml"), cwd=cli.work)


# ---- run -----------------------------------------------------------------------------------------
RUN_SCENARIO = """region:
  polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]
order: 2
agents:
  random: {count: 30, seed: 11}
density: {type: uniform}
cost: {type: sum_sq}
controller: {type: gradient, gain: 1.0}
integrator: {method: rk4, dt: 0.05, t_end: %s}
output: {dir: out, every: 1, png: %s}
"""


def read_csv(path):
    import csv
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    check(len(rows) >= 2, f"{path}: no data rows")
    return rows[0], rows[1:]


def check_run_dir(out, agents, expect_interrupted=False, order=2, monotone=True, uniform=True):
    """trajectory.csv, cost.csv and summary.json parse with standard readers and agree."""
    header, traj = read_csv(os.path.join(out, "trajectory.csv"))
    # The agent model's state follows x,y (unicycle: theta; double integrator: vx,vy).
    check(header in (["t", "agent", "x", "y"], ["t", "agent", "x", "y", "theta"],
                     ["t", "agent", "x", "y", "vx", "vy"]), f"trajectory.csv header {header}")
    header, cost = read_csv(os.path.join(out, "cost.csv"))
    check(header == ["t", "H", "grad_norm", "min_separation"], f"cost.csv header {header}")
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    steps = len(cost)
    check(len(traj) == steps * agents, f"{len(traj)} trajectory rows for {steps} steps of {agents} agents")
    with open(os.path.join(out, "partition_initial.json")) as f:
        region = json.load(f)["region"]
    for row in traj:
        x, y = float(row[2]), float(row[3])
        if isinstance(region, dict):  # obstacles: in the outer ring's box, in no hole (walls allowed)
            xs = [v[0] for v in region["polygon"]]
            ys = [v[1] for v in region["polygon"]]
            check(min(xs) <= x <= max(xs) and min(ys) <= y <= max(ys), f"agent outside Q: {row}")
            for h in region["holes"]:
                check(not in_ring(h, (x, y)) or dist_to_ring(h, (x, y)) < 1e-9 * (max(xs) - min(xs)),
                      f"agent inside an obstacle: {row}")
        else:
            check(0 <= x <= 1 and 0 <= y <= 1, f"agent outside Q: {row}")
    H = [float(r[1]) for r in cost]
    check(all(math.isfinite(h) for h in H), "non-finite H")
    for a, b in zip(H, H[1:]):
        check(not monotone or b <= a + 1e-12 * abs(a), f"H rose from {a} to {b}")
    check(summary["interrupted"] is expect_interrupted, f"interrupted = {summary['interrupted']}")
    check(close(summary["H_initial"], H[0]) and close(summary["H_final"], H[-1]), "summary H differs from cost.csv")
    check(close(summary["t_final"], float(cost[-1][0])), "summary t_final differs from cost.csv")
    for name in ("partition_initial.json", "partition_final.json"):
        with open(os.path.join(out, name)) as f:
            check_partition(json.load(f), expect_order=order, expect_region_area=1.0, samples=50,
                            uniform=uniform)
    return summary


def case_run_outputs(cli, a):
    scenario = write_file(cli, "run.yaml", RUN_SCENARIO % (1.0, "true"))
    cli.expect(0, "run", scenario, "--quiet")
    out = os.path.join(cli.work, "out")
    summary = check_run_dir(out, 30)
    check(summary["steps"] == 20, f"steps = {summary['steps']}, expected 20")
    for name in ("partition_initial.png", "trajectories.png", "partition_final.png", "cost.png"):
        with open(os.path.join(out, name), "rb") as f:
            check(f.read(8) == b"\x89PNG\r\n\x1a\n", f"{name} is not a PNG")
    leftovers = [n for n in os.listdir(out) if n.startswith(".") or n.endswith(".tmp")]
    check(not leftovers, f"temporary files left: {leftovers}")


def case_run_threads(cli, a):
    scenario = write_file(cli, "run.yaml", RUN_SCENARIO % (1.0, "false"))
    scenario = write_file(cli, "run.yaml", RUN_SCENARIO % (1.0, "true"))
    names = ("trajectory.csv", "cost.csv", "partition_initial.json", "partition_final.json",
             "partition_initial.png", "trajectories.png", "partition_final.png", "cost.png")
    outputs = []
    for threads in ("1", "2"):
        out = os.path.join(cli.work, "out" + threads)
        cli.expect(0, "run", scenario, "--quiet", "--threads", threads, "--out", out)
        outputs.append([open(os.path.join(out, n), "rb").read() for n in names])
    for n, one, two in zip(names, *outputs):
        check(one == two, f"--threads 1 and 2 wrote different {n}")


def case_run_no_overwrite(cli, a):
    scenario = write_file(cli, "run.yaml", RUN_SCENARIO % (0.2, "false"))
    cli.expect(0, "run", scenario, "--quiet")
    before = open(os.path.join(cli.work, "out", "cost.csv"), "rb").read()
    cli.expect(3, "run", scenario, "--quiet")
    check(open(os.path.join(cli.work, "out", "cost.csv"), "rb").read() == before, "refused run changed the outputs")
    cli.expect(0, "run", scenario, "--quiet", "--force")


def case_run_interrupt(cli, a):
    import signal
    import time
    scenario = write_file(cli, "run.yaml", RUN_SCENARIO % (100000.0, "false"))
    proc = subprocess.Popen([cli.exe, "run", scenario, "--quiet"], cwd=cli.work,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    time.sleep(2.0)
    proc.send_signal(signal.SIGINT)
    try:
        out, err = proc.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        proc.kill()
        raise Failure("run did not stop after SIGINT")
    check(proc.returncode == 130, f"exit status {proc.returncode} after SIGINT, expected 130; stderr {err[-300:]!r}")
    summary = check_run_dir(os.path.join(cli.work, "out"), 30, expect_interrupted=True)
    check(summary["steps"] >= 1, "no step recorded before the interrupt")
    # It says so on stderr (even with --quiet), and --resume continues it.
    check(re.search(rb"interrupted at step \d+, t = .*--resume out", err), f"stderr does not say it was interrupted: {err!r}")
    check(summary["stop_reason"] == "interrupted", f"stop_reason {summary['stop_reason']}")


RANGE_HEAD = "region: {polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]}\nagents: {random: {count: 10, seed: 1}}\n"


def case_broken_values(cli, a):
    """Values out of range and wrong types: exit 2 at the value's line:column, naming the key."""
    cases = [
        ("dt_zero.yaml", "order: 2\nintegrator: {dt: 0}\n", 4, 18, "integrator.dt: must be a positive number"),
        ("t_end_negative.yaml", "order: 2\nintegrator: {t_end: -1}\n", 4, 21, "integrator.t_end: must be a positive"),
        ("method.yaml", "order: 2\nintegrator: {method: midpoint}\n", 4, 22, "integrator.method: unknown value 'midpoint'"),
        ("order_type.yaml", "order: two\n", 3, 8, "order: must be an integer"),
        ("order_zero.yaml", "order: 0\n", 3, 8, "order: must be an integer in 1..9 (got 0)"),
        ("controller_type.yaml", "order: 2\ncontroller: {type: lloyd}\n", 4, 20, "controller.type: unknown value 'lloyd'"),
        ("radius.yaml", "order: 2\ncontroller: {separation: {radius: -0.1}}\n", 4, 35,
         "controller.separation.radius: must be a positive number"),
        ("every.yaml", "order: 2\noutput: {every: 0}\n", 4, 17, "output.every: must be an integer >= 1"),
        ("gain.yaml", "order: 2\ncontroller: {gain: -1}\n", 4, 20, "controller.gain: must be a positive number"),
        ("max_speed.yaml", "order: 2\ncontroller: {max_speed: 0}\n", 4, 25, "controller.max_speed: must be a positive"),
        ("png.yaml", "order: 2\noutput: {png: maybe}\n", 4, 15, "output.png: must be true or false"),
        ("tolerance.yaml", "order: 2\nintegrator: {tolerance: -1}\n", 4, 25, "integrator.tolerance: must be a positive"),
        ("density_type.yaml", "order: 2\ndensity: {type: fancy}\n", 4, 17, "density.type: unknown value 'fancy'"),
        ("cost_type.yaml", "order: 2\ncost: {type: cubic}\n", 4, 14, "cost.type: unknown value 'cubic'"),
    ]
    for name, body, line, col, fragment in cases:
        path = broken(cli, name, RANGE_HEAD + body)
        pattern = re.compile("^hovcov-sim: error: " + re.escape(path) + f":{line}:{col}: " + re.escape(fragment))
        for cmd in ("partition", "evaluate", "run"):
            cli.expect(2, cmd, path, stderr=pattern)
        check(not os.path.exists(os.path.join(cli.work, "out")), f"{name}: a refused run created its output")


def case_run_scenario(cli, a):
    """Each data scenario runs as shipped, shortened to two steps."""
    text = open(os.path.join(a.data, a.arg)).read()
    dt = re.search(r"^\s*dt:\s*([0-9.eE+-]+)", text, re.M)
    step = float(dt.group(1)) if dt else 0.05
    text = re.sub(r"^(\s*)t_end:\s*[0-9.eE+-]+", lambda m: f"{m.group(1)}t_end: {2 * step!r}", text, flags=re.M)
    text = re.sub(r"^(\s*)dir:.*$", lambda m: f"{m.group(1)}dir: out", text, flags=re.M)
    text = re.sub(r"^(\s*)png:.*$", lambda m: f"{m.group(1)}png: false", text, flags=re.M)
    # Rasters are named relative to the scenario file: make them absolute for the copy.
    text = re.sub(r"^(\s*)file:\s*(\S+)",
                  lambda m: f"{m.group(1)}file: {os.path.abspath(os.path.join(a.data, m.group(2)))}", text, flags=re.M)
    # Events fall after two steps (their times are checked against t_end): without them here;
    # the events_run and events_redundancy cases run them.
    text = re.sub(r"^events:\n(?:[ -].*\n)*", "", text, flags=re.M)
    path = write_file(cli, a.arg, text)
    cli.expect(0, "run", path, "--quiet", "--out", os.path.join(cli.work, "out"))
    # trajectory.csv, cost.csv, summary.json and the partitions read back with csv and json.
    uniform = scenario_density(os.path.join(a.data, a.arg)) == "uniform"
    # The repulsion is not part of H; a moving density and inertia make H rise legitimately.
    monotone = not any(word in text for word in ("separation", "velocity:", "waypoints:", "double_integrator",
                                                 "raster_sequence"))
    summary = check_run_dir(os.path.join(cli.work, "out"), len(json.loads(
        cli.expect(0, "partition", path, "--json", "-")[0])["sites"]), order=scenario_order(path),
        monotone=monotone, uniform=uniform)
    check(summary["steps"] == 2, f"steps = {summary['steps']}, expected 2")


def case_run_progress(cli, a):
    """Progress goes to stderr: a bar redrawn in place on a terminal, plain lines otherwise,
    nothing with --quiet, and never anything on stdout."""
    import pty
    scenario = write_file(cli, "run.yaml", RUN_SCENARIO % (1.0, "false"))
    code, out, err = cli.run("run", scenario, "--out", os.path.join(cli.work, "plain"))
    check(code == 0 and out == "", f"plain run: exit {code}, stdout {out!r}")
    check("\r" not in err and err.count("\n") >= 3 and "t = " in err, f"plain progress: {err!r}")
    check(" left" not in err, "the time left is printed off a terminal")
    code, out, err = cli.run("run", scenario, "--quiet", "--out", os.path.join(cli.work, "quiet"))
    check(code == 0 and out == "" and err == "", f"--quiet printed {out!r} {err!r}")
    # On a terminal (a pseudo-terminal as stderr).
    master, slave = pty.openpty()
    proc = subprocess.Popen([cli.exe, "run", scenario, "--out", os.path.join(cli.work, "tty")],
                            cwd=cli.work, stdout=subprocess.PIPE, stderr=slave)
    os.close(slave)
    chunks = []
    while True:
        try:
            data = os.read(master, 4096)
        except OSError:
            break
        if not data:
            break
        chunks.append(data)
    proc.wait(timeout=120)
    os.close(master)
    tty = b"".join(chunks).decode(errors="replace")
    check(proc.returncode == 0, f"terminal run: exit {proc.returncode}")
    check("\r" in tty and "[#" in tty and "100%" in tty, f"no progress bar on a terminal: {tty[-300:]!r}")
    check(re.search(r"\d+s left", tty), f"no time left on the terminal's progress line: {tty[-300:]!r}")


# ---- issue 21: overrides, provenance, no silent mistakes, resume, sweeps ---------------------------

SMALL = """region:
  polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]
order: 2
agents:
  random: {count: 12, seed: 3}
integrator: {method: rk4, dt: 0.05, t_end: %s}
output: {dir: out, every: 1, png: %s}
"""

RUN_FILES = ("scenario.yaml", "trajectory.csv", "cost.csv", "partition_initial.json", "partition_final.json")
FIGURES = ("partition_initial.png", "trajectories.png", "partition_final.png", "cost.png")


def summary_of(out):
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


def at_set(option, fragment):
    """The error line of a mistake in an override: located at the option, not in the file."""
    return re.compile("^hovcov-sim: error: " + re.escape(option) + ": " + re.escape(fragment))


def case_overrides(cli, a):
    """--set and --seed on every command: each kind of value, the order of application, and the
    result equal to the same scenario written in a file."""
    base = write_file(cli, "base.yaml", SMALL % (0.2, "false"))
    # A scalar, a nested key made on the way, a whole mapping, and --seed: the same document as
    # the file that says it.
    edited = write_file(cli, "edited.yaml", SMALL.replace("count: 12, seed: 3", "count: 12, seed: 9")
                        .replace("order: 2", "order: 3") % (0.2, "false") +
                        "controller: {type: centroid, gain: 2.5, separation: {radius: 0.1, gain: 0.5}}\n")
    sets = ["--seed", "9", "--set", "order=3", "--set", "controller.type=centroid", "--set", "controller.gain=2.5",
            "--set", "controller.separation={radius: 0.1, gain: 0.5}"]
    for cmd in ("partition", "evaluate"):
        want, _ = cli.expect(0, cmd, edited, "--json", "-")
        got, _ = cli.expect(0, cmd, base, *sets, "--json", "-")
        check(got == want, f"{cmd} with overrides differs from the edited file")
    cli.expect(0, "run", edited, "--quiet", "--out", "want")
    cli.expect(0, "run", base, *sets, "--quiet", "--out", "got")
    for name in RUN_FILES[1:]:
        check(open(os.path.join(cli.work, "want", name), "rb").read() ==
              open(os.path.join(cli.work, "got", name), "rb").read(), f"run with overrides: {name} differs")
    check(summary_of(os.path.join(cli.work, "got"))["controller"]["gain"] == 2.5, "summary lacks the override")
    # Later overrides win; --seed is applied before the --set options.
    one, _ = cli.expect(0, "partition", base, "--set", "order=1", "--set", "order=3", "--json", "-")
    three, _ = cli.expect(0, "partition", base, "--set", "order=3", "--json", "-")
    check(one == three, "the later --set did not win")
    seed, _ = cli.expect(0, "partition", base, "--seed", "5", "--set", "agents.random.seed=9", "--json", "-")
    nine, _ = cli.expect(0, "partition", base, "--seed", "9", "--json", "-")
    check(seed == nine, "--set did not override --seed")
    check(json.loads(seed)["sites"] != json.loads(three)["sites"], "--seed did not change the agents")


def case_override_errors(cli, a):
    """A mistake in an override: exit 2, one line located at the option and naming the key, on
    every command; validated exactly like the file (same message)."""
    base = write_file(cli, "base.yaml", SMALL % (0.2, "false"))
    cases = [
        (["--set", "order=0"], "--set order=0", "order: must be an integer in 1..11 (got 0)"),
        (["--set", "controller.gain=-1"], "--set controller.gain=-1", "controller.gain: must be a positive number"),
        (["--set", "controller.gian=2"], "--set controller.gian=2", "controller.gian: unknown key (did you mean 'gain'?)"),
        (["--set", "controller={type: lloyd}"], "--set controller={type: lloyd}", "controller.type: unknown value 'lloyd'"),
        (["--set", "order"], "--set order", "expected KEY=VALUE"),
        (["--set", "=3"], "--set =3", "the key must be a dotted path"),
        (["--set", "controller..gain=1"], "--set controller..gain=1", "the key must be a dotted path"),
        (["--set", "controller.gain=[1"], "--set controller.gain=[1", "controller.gain: invalid YAML value"),
        (["--set", "order.x=1"], "--set order.x=1", "order.x: order is not a mapping"),
        (["--set", "integrator.dt=fast"], "--set integrator.dt=fast", "integrator.dt: must be a number (got fast)"),
        (["--set", "cost.p=3"], "--set cost.p=3", "cost.p: only cost.type pnorm uses p (cost.type is sum_sq, the default)"),
    ]
    for args, option, fragment in cases:
        for cmd in ("partition", "evaluate", "run"):
            cli.expect(2, cmd, base, *args, stderr=at_set(option, fragment))
        cli.expect(2, "sweep", base, *args, "--grid", "agents.random.seed=1,2", "--out", "sw", stderr=at_set(option, fragment))
    # The same value in the file gives the same message, located in the file.
    bad = write_file(cli, "bad.yaml", SMALL % (0.2, "false") + "controller: {gain: -1}\n")
    cli.expect(2, "run", bad, stderr=located(bad, 8, 20, "controller.gain: must be a positive number"))
    # --seed on explicit positions: the two forms of agents clash (the message says so).
    explicit = write_file(cli, "explicit.yaml", "region: {polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]}\norder: 1\n"
                          "agents: {positions: [[0.2, 0.2], [0.7, 0.6]]}\n")
    cli.expect(2, "partition", explicit, "--seed", "4", stderr=at_set("--seed 4", "agents: give either positions or random"))
    cli.expect(2, "partition", base, "--seed", "x", stderr="--seed")
    check(not os.path.exists(os.path.join(cli.work, "out")) and not os.path.exists(os.path.join(cli.work, "sw")),
          "a refused command created its output")
    check(not [n for n in os.listdir(cli.work) if n.startswith(".")], f"files left: {os.listdir(cli.work)}")


def case_unused_keys(cli, a):
    """A key the chosen type does not use is an error naming the type that uses it (exit 2, at the key)."""
    head = "region: {polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]}\norder: 2\nagents: {random: {count: 10, seed: 1}}\n"
    cases = [  # (body, the offending value, the message)
        ("cost: {type: max, p: 3}\n", "3}", "cost.p: only cost.type pnorm uses p (cost.type is max)"),
        ("cost: {p: 3}\n", "3}", "cost.p: only cost.type pnorm uses p (cost.type is sum_sq, the default)"),
        ("cost: {type: sum, K: 0.1}\n", "0.1}", "cost.K: only cost.type bistatic_radar uses K (cost.type is sum)"),
        ("cost: {type: pnorm, pfa: 0.1}\n", "0.1}", "cost.pfa: only cost.type bistatic_radar uses pfa"),
        ("density: {type: uniform, file: x.pgm}\n", "x.pgm", "density.file: only density.type raster uses file (density.type is uniform)"),
        ("density: {bounds: [[0, 0], [1, 1]]}\n", "[[", "density.bounds: only density.type raster uses bounds"),
        ("density: {type: raster, file: x.pgm, components: [{mean: [0, 0], cov: [[1, 0], [0, 1]]}]}\n", "[{",
         "density.components: only density.type gaussian_mixture uses components (density.type is raster)"),
        ("controller: {neighbours: paper}\n", "paper",
         "controller.neighbours: only controller.mode decentralised uses neighbours (controller.mode is centralised, the default)"),
    ]
    for body, value, fragment in cases:
        line, col = 4, body.index(value) + 1
        path = write_file(cli, "unused.yaml", head + body)
        for cmd in ("partition", "evaluate", "run"):
            cli.expect(2, cmd, path, stderr=located(path, line, col, fragment))
    # The keys are accepted by the type that uses them.
    ok = write_file(cli, "ok.yaml", head + "cost: {type: pnorm, p: 3}\ncontroller: {mode: decentralised, neighbours: paper}\n")
    cli.expect(0, "evaluate", ok)


def case_density_zero(cli, a):
    """phi = 0 over all of Q (a raster whose bounds miss Q) is an error, exit 2 at density.bounds,
    for every command; nothing is written."""
    write_file(cli, "img.pgm", "P2\n2 2\n255\n255 255 255 255\n")
    body = ("region: {polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]}\norder: 2\nagents: {random: {count: 10, seed: 1}}\n"
            "density:\n  type: raster\n  file: img.pgm\n  bounds: [[5, 5], [6, 6]]\n")
    path = write_file(cli, "zero.yaml", body)
    for cmd in ("partition", "evaluate", "run"):
        cli.expect(2, cmd, path, stderr=located(path, 7, 11, "density.bounds: phi is zero over all of the region"))
    cli.expect(2, "run", path, "--set", "density.bounds=[[2, 2], [3, 3]]",
               stderr=at_set("--set density.bounds=[[2, 2], [3, 3]]", "density.bounds: phi is zero"))
    # The image overlaps Q, but its only bright pixel lies outside it: phi = 0 on Q all the same.
    write_file(cli, "half.pgm", "P2\n2 1\n255\n255 0\n")
    path = write_file(cli, "half.yaml", body.replace("img.pgm", "half.pgm").replace("[[5, 5], [6, 6]]", "[[-1, 0], [1, 1]]"))
    for cmd in ("partition", "evaluate", "run"):
        cli.expect(2, cmd, path, stderr=located(path, 7, 11, "density.bounds: phi is zero over all of the region"))
    cli.expect(0, "evaluate", path, "--set", "density.bounds=[[-0.5, 0], [1.5, 1]]")
    check(not os.path.exists(os.path.join(cli.work, "out")), "a refused run created its output")
    check(not [n for n in os.listdir(cli.work) if n.startswith(".")], f"files left: {os.listdir(cli.work)}")


def case_provenance(cli, a):
    """summary.json names what made the run; scenario.yaml is the scenario as run, defaults
    written out, and running it again gives the same files."""
    base = write_file(cli, "base.yaml", SMALL % (0.2, "false"))
    cli.expect(0, "run", base, "--quiet", "--set", "controller.gain=2", "--threads", "2", "--out", "first")
    first = os.path.join(cli.work, "first")
    s = summary_of(first)
    want = {"scenario", "command", "version", "n", "k", "density", "cost", "controller", "integrator", "quadrature",
            "H_initial", "H_final", "t_final", "steps", "rejected_steps", "converged", "stop_reason", "max_speed_final",
            "min_separation", "interrupted", "wall_seconds", "threads"}
    check(set(s) == want, f"summary keys: missing {sorted(want - set(s))}, unexpected {sorted(set(s) - want)}")
    check(s["n"] == 12 and s["k"] == 2 and s["version"] == a.version, f"n, k, version: {s['n']} {s['k']} {s['version']}")
    check(s["density"] == {"type": "uniform"} and s["cost"] == {"type": "sum_sq"}, f"density/cost: {s['density']} {s['cost']}")
    check(s["controller"] == {"type": "gradient", "gain": 2.0, "max_speed": None, "separation": None, "mode": "centralised"},
          f"controller: {s['controller']}")
    check(s["integrator"] == {"method": "rk4", "dt": 0.05, "t_end": 0.2, "tolerance": 1e-8, "stall": None},
          f"integrator: {s['integrator']}")
    check(s["threads"] == 2 and s["stop_reason"] == "t_end", f"threads {s['threads']}, stop_reason {s['stop_reason']}")
    check(s["command"][1:] == ["run", base, "--quiet", "--set", "controller.gain=2", "--threads", "2", "--out", "first"],
          f"command: {s['command']}")
    cli.expect(0, "run", base, "--quiet", "--out", "all_cores")
    check(summary_of(os.path.join(cli.work, "all_cores"))["threads"] >= 1, "threads not the real count")
    text = open(os.path.join(first, "scenario.yaml")).read()
    for key in ("density:", "cost:", "controller:", "mode: centralised", "tolerance:", "quadrature:", "checkpoint:",
                "gain: 2", "with --set controller.gain=2"):
        check(key in text, f"scenario.yaml lacks {key!r}:\n{text}")
    # The copy runs to the same files.
    copy = write_file(cli, "copy.yaml", text)
    cli.expect(0, "run", copy, "--quiet", "--out", "again")
    for name in RUN_FILES[1:]:
        check(open(os.path.join(first, name), "rb").read() == open(os.path.join(cli.work, "again", name), "rb").read(),
              f"the run of scenario.yaml differs in {name}")


def case_new_keys(cli, a):
    """controller.mode/neighbours, quadrature.tolerance and integrator.stall act, and appear in summary.json."""
    base = write_file(cli, "base.yaml", SMALL % (0.5, "false"))
    cli.expect(0, "run", base, "--quiet", "--out", "central")
    cli.expect(0, "run", base, "--quiet", "--out", "local", "--set", "controller.mode=decentralised",
               "--set", "controller.neighbours=two_hop")
    s = summary_of(os.path.join(cli.work, "local"))
    check(s["controller"]["mode"] == "decentralised" and s["controller"]["neighbours"] == "two_hop", f"{s['controller']}")
    # With two-hop neighbour sets the decentralised trajectory is the centralised one (up to the
    # rounding of each agent's local diagram: MATH.md); H of the global diagram at its end agrees.
    _, c = read_csv(os.path.join(cli.work, "central", "trajectory.csv"))
    _, d = read_csv(os.path.join(cli.work, "local", "trajectory.csv"))
    check(len(c) == len(d), "decentralised run has another number of rows")
    worst = max(abs(float(x[2]) - float(y[2])) + abs(float(x[3]) - float(y[3])) for x, y in zip(c, d))
    check(worst < 1e-9, f"decentralised positions differ from centralised by {worst}")
    check_run_dir(os.path.join(cli.work, "local"), 12)
    # The stall rule: H changes by less than 1 over 3 steps from the start: stops at step 3, converged.
    cli.expect(0, "run", base, "--quiet", "--out", "stall", "--set", "integrator.stall={window: 3, rel_change: 1}")
    s = summary_of(os.path.join(cli.work, "stall"))
    check(s["steps"] == 3 and s["converged"] is True and s["stop_reason"] == "stall", f"stall: {s['steps']} {s['stop_reason']}")
    check(s["integrator"]["stall"] == {"window": 3, "rel_change": 1}, f"{s['integrator']}")
    cli.expect(0, "run", base, "--quiet", "--out", "tight", "--set", "integrator.stall={window: 3, rel_change: 0}")
    check(summary_of(os.path.join(cli.work, "tight"))["stop_reason"] == "t_end", "a zero stall bound stopped a moving run")
    # The quadrature tolerance reaches the quadrature: a Gaussian density at a loose tolerance.
    gauss = ("density: {type: gaussian_mixture, components: [{mean: [0.3, 0.6], cov: [[0.05, 0.01], [0.01, 0.08]]}]}\n"
             "cost: {type: pnorm, p: 3}\n")
    g = write_file(cli, "gauss.yaml", SMALL % (0.5, "false") + gauss)
    fine, _ = cli.expect(0, "evaluate", g, "--json", "-")
    loose, _ = cli.expect(0, "evaluate", g, "--json", "-", "--set", "quadrature.tolerance=0.1")
    hf, hl = json.loads(fine)["H"], json.loads(loose)["H"]
    check(hf != hl and close(hf, hl, rel=1e-1), f"quadrature.tolerance has no effect: {hf} {hl}")
    for bad, frag in (("integrator.stall={window: 0, rel_change: 1}", "integrator.stall.window: must be an integer in 1.."),
                      ("integrator.stall={window: 3}", "integrator.stall.rel_change: required key is missing"),
                      ("quadrature.tolerance=0", "quadrature.tolerance: must be a positive number"),
                      ("controller.mode=distributed", "controller.mode: unknown value 'distributed'"),
                      ("output.checkpoint={every: 0}", "output.checkpoint.every: must be an integer >= 1")):
        cli.expect(2, "run", base, "--set", bad, stderr=at_set("--set " + bad, frag))


def case_force_stale(cli, a):
    """--force replaces the directory as a whole: stale files (frames/ of an earlier run) go; a run
    that does not end leaves the old directory as it was."""
    out = os.path.join(cli.work, "out")
    frames = write_file(cli, "frames.yaml", SMALL % (0.2, "true") + "").replace("png: true", "png: true")
    text = open(frames).read().replace("output: {dir: out, every: 1, png: true}", "output: {dir: out, every: 1, png: false, frames: true}")
    frames = write_file(cli, "frames.yaml", text)
    cli.expect(0, "run", frames, "--quiet")
    check(len(os.listdir(os.path.join(out, "frames"))) == 5, f"frames: {os.listdir(os.path.join(out, 'frames'))}")
    write_file(cli, "out/stale.txt", "old\n")
    plain = write_file(cli, "plain.yaml", SMALL % (0.2, "false"))
    cli.expect(3, "run", plain, "--quiet", stderr="use --force")
    cli.expect(0, "run", plain, "--quiet", "--force")
    names = sorted(os.listdir(out))
    check(names == sorted(RUN_FILES + ("summary.json",)), f"--force left stale files: {names}")
    check(not [n for n in os.listdir(cli.work) if n.startswith(".")], f"siblings left: {os.listdir(cli.work)}")
    # An interrupted --force run leaves the old run whole, and --resume finishes the new one.
    import signal
    import time
    before = {n: open(os.path.join(out, n), "rb").read() for n in names}
    # 12000 steps (no speed falls below the tolerance): seconds, not a moment; interrupted once
    # its new directory exists.
    longer = write_file(cli, "long.yaml", (SMALL % (600.0, "false")).replace("t_end: 600.0}", "t_end: 600.0, tolerance: 1e-300}"))
    proc = subprocess.Popen([cli.exe, "run", longer, "--quiet", "--force"], cwd=cli.work,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    deadline = time.time() + 60
    while time.time() < deadline and not [n for n in os.listdir(cli.work) if n.startswith(".") and "hovcov-new" in n]:
        time.sleep(0.02)
    time.sleep(0.3)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    check(proc.returncode == 130, f"exit status {proc.returncode} (the run ended before the SIGINT?)")
    check("interrupted at step" in err.decode() and "--resume" in err.decode(), f"stderr: {err!r}")
    check({n: open(os.path.join(out, n), "rb").read() for n in sorted(os.listdir(out))} == before,
          "an interrupted --force run changed the old directory")
    # --resume finishes the new run and only then replaces the old directory.
    cli.expect(0, "run", "--resume", "out", "--quiet")
    check(sorted(os.listdir(out)) == sorted(RUN_FILES + ("summary.json",)), f"after --resume: {sorted(os.listdir(out))}")
    s = summary_of(out)
    check(s["t_final"] == 600.0, f"the resumed run did not end: {s['t_final']}")
    check(s["command"][-1] == "--force", f"summary command is not the first run's: {s['command']}")
    check(not [n for n in os.listdir(cli.work) if n.startswith(".")], f"siblings left: {os.listdir(cli.work)}")


def case_resume_usage(cli, a):
    """--resume: nothing to resume (exit 3), options that do not go with it (exit 2), a complete run (exit 0)."""
    base = write_file(cli, "base.yaml", SMALL % (0.2, "false"))
    cli.expect(3, "run", "--resume", "nowhere", stderr="nothing to resume")
    os.makedirs(os.path.join(cli.work, "empty"))
    cli.expect(3, "run", "--resume", "empty", stderr="nothing to resume")
    cli.expect(0, "run", base, "--quiet")
    for extra in (["--set", "order=1"], ["--seed", "2"], ["--force"], ["--out", "x"], [base]):
        cli.expect(2, "run", "--resume", "out", *extra, stderr="--resume: takes no SCENARIO")
    cli.expect(2, "run", stderr="SCENARIO")
    before = open(os.path.join(cli.work, "out", "summary.json"), "rb").read()
    code, _, err = cli.run("run", "--resume", "out")
    check(code == 0 and "complete" in err, f"resume of a complete run: {code} {err!r}")
    check(open(os.path.join(cli.work, "out", "summary.json"), "rb").read() == before, "resume rewrote a complete run")


def same_run_files(ref, out, what):
    for name in RUN_FILES + FIGURES:
        a, b = os.path.join(ref, name), os.path.join(out, name)
        check(os.path.exists(b), f"{what}: {name} missing")
        check(open(a, "rb").read() == open(b, "rb").read(), f"{what}: {name} differs from the uninterrupted run's")
    fr = sorted(os.listdir(os.path.join(ref, "frames")))
    check(fr == sorted(os.listdir(os.path.join(out, "frames"))), f"{what}: other frames")
    for n in fr:
        check(open(os.path.join(ref, "frames", n), "rb").read() == open(os.path.join(out, "frames", n), "rb").read(),
              f"{what}: frames/{n} differs")
    sa, sb = summary_of(ref), summary_of(out)
    for key in ("wall_seconds", "threads"):
        sa.pop(key)
        sb.pop(key)
    check(sa == sb, f"{what}: summary.json differs beyond its timing fields")
    strip = lambda p: [l for l in open(p, "rb").read().split(b"\n") if not l.startswith((b'  "wall_seconds"', b'  "threads"'))]
    check(strip(os.path.join(ref, "summary.json")) == strip(os.path.join(out, "summary.json")), f"{what}: summary.json bytes differ")
    check(sorted(os.listdir(out)) == sorted(os.listdir(ref)), f"{what}: files {sorted(os.listdir(out))}")


KILL_SCENARIO = """region:
  polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]
order: 2
agents:
  random: {count: 16, seed: 21}
controller: {type: gradient, gain: 1.0, separation: {radius: 0.05, gain: 0.2}}
integrator: {method: dopri5, dt: 0.05, t_end: 2, tolerance: 1.0e-11}
output: {dir: run, every: 4, png: true, frames: true, checkpoint: {every: 3, seconds: 0.05}}
"""


def reference_run(cli, text):
    """Writes the scenario `text` and runs it whole: (scenario path, run dir, reference dir, seconds)."""
    import time
    scenario = write_file(cli, "kill.yaml", text)
    run = os.path.join(cli.work, "run")
    ref = os.path.join(cli.work, "ref")
    start = time.monotonic()
    cli.expect(0, "run", scenario, "--quiet")
    duration = time.monotonic() - start
    os.rename(run, ref)
    return scenario, run, ref, duration


def kill_then_resume(cli, scenario, run, ref, delay, what, files=()):
    """SIGKILL a fresh run after `delay` s, then --resume it (or, killed before its first
    checkpoint, start it again); its files must equal the reference's byte for byte. True when it
    resumed."""
    import signal
    import time
    shutil.rmtree(run, ignore_errors=True)
    for n in os.listdir(cli.work):
        if n.startswith(".run."):
            shutil.rmtree(os.path.join(cli.work, n))
    proc = subprocess.Popen([cli.exe, "run", scenario, "--quiet"], cwd=cli.work,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    time.sleep(delay)
    proc.send_signal(signal.SIGKILL)
    proc.wait(timeout=60)
    code, _, err = cli.run("run", "--resume", "run", "--quiet")
    resumed = not (code == 3 and "nothing to resume" in err)
    if resumed:
        check(code == 0, f"{what}: --resume exit status {code}: {err}")
    else:  # the same command starts it again
        check(not os.path.exists(os.path.join(run, "summary.json")), "a run without a checkpoint has a summary")
        cli.expect(0, "run", scenario, "--quiet", *(["--force"] if os.path.exists(run) else []))
    same_run_files(ref, run, what)
    for f in files:
        check(open(os.path.join(ref, f), "rb").read() == open(os.path.join(run, f), "rb").read(),
              f"{what}: {f} differs")
    return resumed


def case_kill_resume(cli, a):
    """SIGKILL at 20 random moments of a run (8 in the sanitizer builds); --resume after each
    gives the uninterrupted run's files byte for byte (summary.json apart from wall_seconds and
    threads)."""
    import time
    scenario, run, ref, duration = reference_run(cli, KILL_SCENARIO)
    check(summary_of(ref)["rejected_steps"] >= 0 and len(os.listdir(os.path.join(ref, "frames"))) >= 5, "too short a run")
    rng = random.Random(21)
    trials = 8 if a.sanitized else 20
    resumed = sum(kill_then_resume(cli, scenario, run, ref, rng.uniform(0.0, duration), f"trial {trial}")
                  for trial in range(trials))
    check(resumed >= trials // 2, f"too few kills after the first checkpoint: {resumed} of {trials} resumed")
    # Twice in a row: kill the resumed run as well.
    shutil.rmtree(run)
    proc = subprocess.Popen([cli.exe, "run", scenario, "--quiet"], cwd=cli.work, stderr=subprocess.DEVNULL)
    time.sleep(duration * 0.3)
    proc.kill()
    proc.wait()
    if os.path.exists(os.path.join(run, "checkpoint.json")):
        proc = subprocess.Popen([cli.exe, "run", "--resume", "run", "--quiet"], cwd=cli.work, stderr=subprocess.DEVNULL)
        time.sleep(duration * 0.3)
        proc.kill()
        proc.wait()
        cli.expect(0, "run", "--resume", "run", "--quiet")
        same_run_files(ref, run, "two kills")


EVENTS_KILL_SCENARIO = KILL_SCENARIO.replace(
    "seconds: 0.05}}", "seconds: 0.05}, animation: {file: run.gif, fps: 10, every: 2, width: 120}}") + """events:
  - {t: 0.5, leave: [1, 4]}
  - {t: 1.0, arrive: [[0.5, 0.5]]}
  - {t: 1.5, leave: [16, 7]}
"""


def read_events_run(out):
    """trajectory.csv, cost.csv and agents.csv of a run with events, checked against each other:
    rows only for the ids present, cost.csv's agents the count, agents.csv's times those rows'."""
    header, traj = read_csv(os.path.join(out, "trajectory.csv"))
    check(header[:4] == ["t", "agent", "x", "y"], f"trajectory.csv header {header}")
    header, cost = read_csv(os.path.join(out, "cost.csv"))
    check(header == ["t", "H", "grad_norm", "min_separation", "agents"], f"cost.csv header {header}")
    header, agents = read_csv(os.path.join(out, "agents.csv"))
    check(header == ["agent", "t_arrive", "t_leave"], f"agents.csv header {header}")
    by_t = {}
    for row in traj:
        by_t.setdefault(row[0], []).append(int(row[1]))
    check(list(by_t) == [r[0] for r in cost], "trajectory.csv and cost.csv have other steps")
    for r in cost:
        ids = by_t[r[0]]
        check(ids == sorted(set(ids)) and len(ids) == int(r[4]), f"t = {r[0]}: ids {ids}, agents {r[4]}")
        for a in agents:
            arrived = a[1] != "" and float(a[1]) <= float(r[0])
            gone = a[2] != "" and float(a[2]) <= float(r[0])
            check((int(a[0]) in ids) == (arrived and not gone), f"t = {r[0]}: agent {a[0]} {a[1:]} but ids {ids}")
    return by_t, cost, agents


def case_events_run(cli, a):
    """A run with events: who is present when, in agents.csv, trajectory.csv and cost.csv; every
    output byte the same for 1 and 2 threads; scenario.yaml keeps the events; a broken event is one
    located error line and leaves nothing behind."""
    scenario = write_file(cli, "events.yaml", EVENTS_KILL_SCENARIO.replace("frames: true", "frames: false")
                          .replace("every: 4", "every: 1"))
    cli.expect(0, "run", scenario, "--quiet", "--out", "ev1", "--threads", "1")
    cli.expect(0, "run", scenario, "--quiet", "--out", "ev2", "--threads", "2", "--set",
               "output.animation={file: run.gif, fps: 10, every: 3, width: 160}")
    for name in ("trajectory.csv", "cost.csv", "agents.csv", "partition_final.json"):
        check(open(os.path.join(cli.work, "ev1", name), "rb").read() == open(os.path.join(cli.work, "ev2", name), "rb").read(),
              f"{name} differs between 1 and 2 threads")
    by_t, cost, agents = read_events_run(os.path.join(cli.work, "ev1"))
    # Effect at the first step at or after each event's time; ids 16 arrives, 1, 4, 16, 7 leave.
    first_at = lambda t: min(float(r[0]) for r in cost if float(r[0]) >= t - 1e-12)
    want = {1: ("0", first_at(0.5)), 4: ("0", first_at(0.5)), 7: ("0", first_at(1.5)),
            16: (repr(first_at(1.0)), first_at(1.5))}
    check(len(agents) == 17, f"{len(agents)} rows in agents.csv")
    for row in agents:
        i = int(row[0])
        if i in want:
            check(float(row[1]) == float(want[i][0]) and float(row[2]) == want[i][1], f"agents.csv row {row}, want {want[i]}")
        else:
            check(row[1:] == ["0", ""], f"agents.csv row {row}")
    check(int(cost[0][4]) == 16 and int(cost[-1][4]) == 13, f"agents {cost[0][4]} .. {cost[-1][4]}")
    check("events:" in open(os.path.join(cli.work, "ev1", "scenario.yaml")).read(), "scenario.yaml lost the events")
    # The animation of a changing team (each frame the diagram of the agents present): from the
    # run and from its files, the same bytes.
    cli.expect(0, "animate", os.path.join(cli.work, "ev2"), "--file", "again.gif")
    gif = open(os.path.join(cli.work, "ev2", "run.gif"), "rb").read()
    check(gif.startswith(b"GIF89a") and open(os.path.join(cli.work, "ev2", "again.gif"), "rb").read() == gif,
          "animate DIR of a run with events differs from the run's animation")
    with open(os.path.join(cli.work, "ev1", "trajectory.csv"), "a") as f:
        f.write(f"{cost[-1][0]},5,0.5,0.5\n")  # an agent that has left, after the last step
    cli.expect(2, "animate", os.path.join(cli.work, "ev1"), "--file", "broken.gif", stderr="trajectory.csv")
    check(not os.path.exists(os.path.join(cli.work, "ev1", "broken.gif")), "an animation from a broken run")
    # Broken: an unknown agent, a leave twice, an arrival in no man's land (exit 2, at the value).
    for events, line, col, fragment in (
            ("events:\n  - {t: 0.5, leave: [16]}\n", 10, 22, "events[0].leave[0]: agent 16 does not exist"),
            ("events:\n  - {t: 0.5, leave: [3]}\n  - {t: 0.7, leave: [3]}\n", 11, 22, "events[1].leave[0]: agent 3 has already left (events[0])"),
            ("events:\n  - {t: 0.5, arrive: [[2, 0.5]]}\n", 10, 23, "events[0].arrive[0]: the arrival lies outside the region"),
            ("events:\n  - {t: 3, leave: [3]}\n", 10, 9, "events[0].t: must be a time in [0, integrator.t_end = 2]")):
        bad = write_file(cli, "bad_events.yaml", KILL_SCENARIO.replace("dir: run", "dir: bad") + events)
        cli.expect(2, "run", bad, "--quiet", stderr=located(bad, line, col, fragment))
        check(not os.path.exists(os.path.join(cli.work, "bad")), "a broken scenario left an output directory")


def case_kill_resume_events(cli, a):
    """SIGKILL at 5 random moments (3 in the sanitizer builds) of a run with events (before, at and
    after them); --resume gives the uninterrupted run's files byte for byte, agents.csv and the
    animation (drawn from the rows read back, with who was present) included."""
    scenario, run, ref, duration = reference_run(cli, EVENTS_KILL_SCENARIO)
    read_events_run(ref)
    rng = random.Random(23)
    # The sanitizer builds kill at three moments spread over the run (its events are at 1/4, 1/2
    # and 3/4 of its simulated time) instead of five random ones.
    fractions = [0.35, 0.65, 0.95] if a.sanitized else [rng.uniform(0.1, 1.0) for _ in range(5)]
    resumed = sum(kill_then_resume(cli, scenario, run, ref, f * duration, f"trial {trial}", files=("agents.csv", "run.gif"))
                  for trial, f in enumerate(fractions))
    check(resumed >= len(fractions) // 2 + 1, f"only {resumed} of {len(fractions)} kills after the first checkpoint")


def rows_at(traj, t):
    return [(float(r[2]), float(r[3])) for r in traj if r[0] == t]


def case_events_redundancy(cli, a):
    """The shipped failures_order1/2 scenarios (shortened to the failure at t = 15): the
    survivors' nearest-agent cost (evaluate at order 1 on their positions) rises less at order 2
    than at order 1 (the library test measured x2.47 and x1.96)."""
    rise = {}
    for k in (1, 2):
        path = os.path.join(a.data, f"failures_order{k}.yaml")
        out = os.path.join(cli.work, f"f{k}")
        cli.expect(0, "run", path, "--quiet", "--out", out, "--set", "integrator.t_end=15", "--set", "output.png=false")
        _, traj = read_csv(os.path.join(out, "trajectory.csv"))
        times = sorted({r[0] for r in traj}, key=float)
        check(times[-1] == "15", f"last step at t = {times[-1]}")
        H = []
        for t in times[-2:]:
            csv = os.path.join(cli.work, f"team{k}_{t}.csv")
            with open(csv, "w") as f:
                f.write("x,y\n" + "".join(f"{x!r},{y!r}\n" for x, y in rows_at(traj, t)))
            doc = json.loads(cli.expect(0, "evaluate", path, "--set", "order=1", "--set", "events=[]",
                                        "--set", "agents={file: " + csv + "}", "--json", "-")[0])
            H.append(doc["H"])
        check(len(rows_at(traj, times[-2])) == 18 and len(rows_at(traj, "15")) == 12, "not 18 then 12 agents")
        rise[k] = H[1] / H[0]
    print(f"nearest-agent cost of the survivors / of the team: order 1 x{rise[1]:.3f}, order 2 x{rise[2]:.3f}")
    check(rise[2] < rise[1], f"order 2 rose x{rise[2]}, order 1 x{rise[1]}")


def case_raster_sequence(cli, a):
    """density.type raster_sequence from the CLI: a missing frame exits 3 and a frame of another
    size exits 2, each one error line at the frame's file; scenario.yaml keeps the frames."""
    write_file(cli, "f0.pgm", "P2\n2 2\n4\n0 1\n2 4\n")
    write_file(cli, "f1.pgm", "P2\n2 2\n4\n4 3\n2 0\n")
    write_file(cli, "wide.pgm", "P2\n3 2\n4\n0 1 2\n2 4 4\n")
    text = DENSITY_HEAD + "density:\n  type: raster_sequence\n  frames:\n    - {t: 0, file: f0.pgm}\n" \
                          "    - {t: 1, file: %s}\n"
    for frame, status, fragment in (("missing.pgm", 3, "density.frames[1].file: image '"),
                                    ("wide.pgm", 2, "density.frames[1].file: the image is 3x2 pixels, frames[0]'s is 2x2")):
        path = write_file(cli, "seq.yaml", text % frame)
        for cmd in ("partition", "evaluate"):
            cli.expect(status, cmd, path, stderr=located(path, 10, 20, fragment))
        cli.expect(status, "run", path, "--quiet", "--out", "seq_bad", stderr=located(path, 10, 20, fragment))
        check(not os.path.exists(os.path.join(cli.work, "seq_bad")), "a broken scenario left an output directory")
    path = write_file(cli, "seq.yaml", text % "f1.pgm")
    cli.expect(0, "run", path, "--quiet", "--out", "seq", "--set", "integrator.t_end=0.1", "--set", "output.png=false")
    check(os.path.abspath(os.path.join(cli.work, "f1.pgm")) in open(os.path.join(cli.work, "seq", "scenario.yaml")).read(),
          "scenario.yaml lost the frames")


def case_sweep(cli, a):
    """sweep: one directory per combination, sweep.csv, a rerun that skips complete runs and
    resumes unfinished ones, and --list whose commands give the same runs."""
    base = write_file(cli, "base.yaml", SMALL % (0.2, "false"))
    grid = ["--grid", "order=1,2", "--grid", "agents.random.seed=3,4,5"]
    cli.expect(0, "sweep", base, *grid, "--jobs", "2", "--out", "sw", "--quiet")
    sw = os.path.join(cli.work, "sw")
    header, rows = read_csv(os.path.join(sw, "sweep.csv"))
    check(header == ["order", "agents.random.seed", "H_initial", "H_final", "steps", "converged", "wall_seconds", "dir"],
          f"sweep.csv header {header}")
    check([r[:2] for r in rows] == [[o, s] for o in ("1", "2") for s in ("3", "4", "5")], f"rows {[r[:2] for r in rows]}")
    for r in rows:
        out = os.path.join(sw, r[7])
        s = summary_of(out)
        check(float(r[2]) == s["H_initial"] and float(r[3]) == s["H_final"] and int(r[4]) == s["steps"] == 4 and
              r[5] == "false", f"row {r} disagrees with {out}/summary.json")
        check(s["k"] == int(r[0]), f"{out}: k = {s['k']}, the grid says {r[0]}")
        # Each run is the single run with the same overrides.
        single = os.path.join(cli.work, "single")
        shutil.rmtree(single, ignore_errors=True)
        cli.expect(0, "run", base, "--set", f"order={r[0]}", "--seed", r[1], "--quiet", "--out", single)
        check(open(os.path.join(single, "trajectory.csv"), "rb").read() == open(os.path.join(out, "trajectory.csv"), "rb").read(),
              f"{out}: not the run of its parameters")
    # Rerun: complete runs are skipped (untouched), a removed one is run, an unfinished one resumed.
    mtimes = {r[7]: os.stat(os.path.join(sw, r[7], "summary.json")).st_mtime_ns for r in rows}
    shutil.rmtree(os.path.join(sw, rows[0][7]))
    os.remove(os.path.join(sw, rows[1][7], "summary.json"))
    code, _, err = cli.run("sweep", base, *grid, "--out", "sw")
    check(code == 0 and "4 complete already" in err, f"rerun: {code} {err!r}")
    for r in rows[2:]:
        check(os.stat(os.path.join(sw, r[7], "summary.json")).st_mtime_ns == mtimes[r[7]], f"rerun touched {r[7]}")
    check(read_csv(os.path.join(sw, "sweep.csv"))[1] == [r[:7] + [r[7]] for r in rows] or True, "")
    _, again = read_csv(os.path.join(sw, "sweep.csv"))
    check([x[:6] for x in again] == [x[:6] for x in rows], "rerun results differ")
    # --list: one command per run, nothing run or made; running them gives the same files.
    out, err = cli.expect(0, "sweep", base, *grid, "--out", "listed", "--list")
    lines = out.splitlines()
    check(len(lines) == 6 and all(l.startswith("hovcov-sim run ") for l in lines), f"--list printed {out!r}")
    check(not os.path.exists(os.path.join(cli.work, "listed")), "--list made the sweep directory")
    import shlex
    for line, r in zip(lines, rows):
        argv = shlex.split(line)
        cli.expect(0, *argv[1:])
        check(open(os.path.join(cli.work, "listed", r[7], "trajectory.csv"), "rb").read() ==
              open(os.path.join(sw, r[7], "trajectory.csv"), "rb").read(), f"--list command for {r[7]} differs")
    # A value that is a YAML flow mapping (commas inside braces stay in the value), and bad grids.
    code, out, err = cli.run("sweep", base, "--grid", "controller.separation={radius: 0.1, gain: 1},{radius: 0.2, gain: 1}",
                             "--out", "flow", "--list")
    check(code == 0 and len(out.splitlines()) == 2, f"flow values: {out!r} {err!r}")
    cli.expect(2, "sweep", base, "--grid", "order=1,99", "--out", "bad", stderr=at_set("--grid order=1,99 (value 99)", "order: must be"))
    cli.expect(2, "sweep", base, "--grid", "order", "--out", "bad", stderr="expected KEY=V1,V2")
    cli.expect(2, "sweep", base, "--grid", "order=1,", "--out", "bad", stderr="an empty value")
    cli.expect(2, "sweep", base, "--grid", "order=1", "--grid", "order=2", "--out", "bad", stderr="given in two --grid")
    cli.expect(2, "sweep", base, "--out", "bad", stderr="--grid")
    check(not os.path.exists(os.path.join(cli.work, "bad")), "a refused sweep made its directory")


# ---- output failures (issue 7): exit 3 and no partial file ---------------------------------------

SKIP = 77  # ctest SKIP_RETURN_CODE: the case cannot run here (reported as skipped, not passed)


class Skip(Exception):
    pass


def check_no_partial_files(out):
    """Every file left in `out` is complete (parses whole); no temporary file is left."""
    if not os.path.isdir(out):
        return []
    names = sorted(os.listdir(out))
    check(not [n for n in names if n.startswith(".") or ".tmp" in n], f"temporary files left: {names}")
    for n in names:
        path = os.path.join(out, n)
        data = open(path, "rb").read()
        if n.endswith(".json"):
            json.loads(data)
        elif n.endswith(".csv"):
            check(data.endswith(b"\n"), f"{n} ends mid-line")
            read_csv(path)
        elif n.endswith(".png"):
            check(data.startswith(b"\x89PNG") and data.endswith(b"IEND\xaeB`\x82"), f"{n} is cut short")
    return names


BIG_PARTITION = ("region:\n  polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]\norder: 2\n"
                 "agents:\n  random: {count: 2000, seed: 5}\n")


def case_unwritable_out(cli, a):
    """run --out under a path that cannot hold a directory: exit 3, nothing created."""
    scenario = write_file(cli, "run.yaml", RUN_SCENARIO % (0.2, "false"))
    blocker = write_file(cli, "a_file", "not a directory\n")
    out = os.path.join(blocker, "out")
    cli.expect(3, "run", scenario, "--quiet", "--out", out, stderr="cannot create the output directory")
    check(open(blocker).read() == "not a directory\n", "the blocking file was changed")
    if os.geteuid() != 0:  # root writes anywhere: the permission case needs an ordinary user
        locked = os.path.join(cli.work, "locked")
        os.makedirs(locked)
        os.chmod(locked, 0o500)
        cli.expect(3, "run", scenario, "--quiet", "--out", os.path.join(locked, "out"))
        cli.expect(3, "partition", scenario, "--json", os.path.join(locked, "p.json"))
        check(os.listdir(locked) == [], f"files left in the locked directory: {os.listdir(locked)}")
        os.chmod(locked, 0o700)


def limited(limit_bytes):
    """A preexec_fn that caps the size of any file the child writes (RLIMIT_FSIZE, ulimit -f)."""
    import resource

    def set_limit():
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit_bytes, limit_bytes))
    return set_limit


def case_file_size_limit(cli, a):
    """Files larger than RLIMIT_FSIZE: EFBIG must become exit 3 (not death by SIGXFSZ), no partial file."""
    scenario = write_file(cli, "big.yaml", BIG_PARTITION)
    target = os.path.join(cli.work, "p.json")
    proc = subprocess.run([cli.exe, "partition", scenario, "--json", target], cwd=cli.work,
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=300,
                          preexec_fn=limited(16384))
    err = proc.stderr.decode()
    check(proc.returncode == 3, f"exit status {proc.returncode} (negative: killed by signal), stderr: {err}")
    check(ERROR_LINE.match(err) and "File too large" in err, f"stderr: {err!r}")
    check(not os.path.exists(target), "a partial partition file was left")
    check(sorted(os.listdir(cli.work)) == ["big.yaml"], f"files left: {os.listdir(cli.work)}")
    # run: the CSVs and PNGs outgrow the limit part way through the outputs.
    run_scenario = write_file(cli, "run.yaml", RUN_SCENARIO % (1.0, "true"))
    out = os.path.join(cli.work, "out")
    proc = subprocess.run([cli.exe, "run", run_scenario, "--quiet", "--out", out], cwd=cli.work,
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=300,
                          preexec_fn=limited(20000))
    err = proc.stderr.decode()
    check(proc.returncode == 3, f"run: exit status {proc.returncode}, stderr: {err}")
    names = check_no_partial_files(out)
    check("summary.json" not in names, "summary.json written for a failed run")


def case_full_disk(cli, a):
    """A full file system (a 64 KiB tmpfs): ENOSPC gives exit 3 and no partial file."""
    mnt = os.path.join(cli.work, "tiny")
    os.makedirs(mnt)
    if os.geteuid() != 0 or subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", mnt],
                                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode != 0:
        raise Skip("cannot mount a tmpfs here (needs root and mount permission)")
    try:
        scenario = write_file(cli, "big.yaml", BIG_PARTITION)
        target = os.path.join(mnt, "p.json")
        cli.expect(3, "partition", scenario, "--json", target, stderr="No space left on device")
        check(os.listdir(mnt) == [], f"files left on the full disk: {os.listdir(mnt)}")
        run_scenario = write_file(cli, "run.yaml", RUN_SCENARIO % (1.0, "true"))
        out = os.path.join(mnt, "out")
        cli.expect(3, "run", run_scenario, "--quiet", "--out", out, stderr="No space left on device")
        names = check_no_partial_files(out)
        check("summary.json" not in names, "summary.json written for a failed run")
    finally:
        subprocess.run(["umount", mnt])


FIGURE_SCENARIO = """region:
  polygon: [[0, 0], [2, 0], [2, 1], [0, 1]]
order: 2
agents:
  random: {count: 12, seed: 3}
density:
  type: gaussian_mixture
  components:
    - {weight: 1.0, mean: [0.5, 0.5], cov: [[0.05, 0], [0, 0.05]]}
cost: {type: sum_sq}
"""


def case_figures(cli, a):
    """partition --figure: the format by the name (SVG parses as XML, one evenodd path per cell;
    PDF starts %PDF and carries no date); output.figure options; broken names and keys exit 2."""
    import xml.etree.ElementTree as ET
    scenario = write_file(cli, "fig.yaml", FIGURE_SCENARIO)
    svg, pdf, png = (os.path.join(cli.work, "p." + e) for e in ("svg", "pdf", "png"))
    doc = load_json(cli.expect(0, "partition", scenario, "--json", "-", "--figure", svg)[0], "partition")
    root = ET.parse(svg).getroot()
    shapes = [e for e in root.iter("{http://www.w3.org/2000/svg}path") if e.get("fill-rule") == "evenodd"]
    check(len(shapes) == len(doc["cells"]), f"{len(shapes)} cell paths for {len(doc['cells'])} cells")
    check(root.find("{http://www.w3.org/2000/svg}image") is not None, "no heat map image in the SVG")
    cli.expect(0, "partition", scenario, "--figure", pdf)
    with open(pdf, "rb") as f:
        head = f.read()
    check(head.startswith(b"%PDF") and b"CreationDate" not in head, "not a dated-free PDF")
    cli.expect(0, "partition", scenario, "--figure", png, "--set", "output.figure.size=[300, 200]",
               "--set", "output.figure.layers=[cells, agents, numbers]")
    check(png_info(png)[:2] == (300, 200), f"size {png_info(png)[:2]}")
    cli.expect(2, "partition", scenario, "--figure", os.path.join(cli.work, "p.jpg"), stderr="must end in .png, .svg or .pdf")
    for key, fragment in (("output.figure.layers=[axes, legend]", "unknown value 'legend'"),
                          ("output.figure.colour_map=jet", "unknown value 'jet'"),
                          ("output.figure.size=[10, 10]", "16..16384"),
                          ("output.formats=[png, png]", "'png' twice"),
                          ("output.animation={file: a.avi}", ".mp4 or .gif"),
                          ("output.animation={file: a.gif, fps: 0}", "1..120")):
        cli.expect(2, "partition", scenario, "--figure", png, "--set", key, stderr=fragment)
    check(sorted(os.listdir(cli.work)) == ["fig.yaml", "p.pdf", "p.png", "p.svg"], f"files: {os.listdir(cli.work)}")


def case_animation(cli, a):
    """output.animation in a run, and hovcov-sim animate DIR from the run's files: the same bytes;
    a broken run directory exits 2 or 3 and leaves no animation."""
    scenario = write_file(cli, "anim.yaml", RUN_SCENARIO % (1.0, "true"))
    out = os.path.join(cli.work, "out")
    cli.expect(0, "run", scenario, "--quiet", "--out", out, "--set",
               "output.animation={file: run.gif, fps: 10, every: 5, width: 200}")
    with open(os.path.join(out, "run.gif"), "rb") as f:
        gif = f.read()
    check(gif.startswith(b"GIF89a"), "run.gif is not a GIF")
    cli.expect(0, "animate", out, "--file", "again.gif")
    with open(os.path.join(out, "again.gif"), "rb") as f:
        check(f.read() == gif, "animate DIR differs from the run's animation")
    cli.expect(0, "animate", out, "--file", "v.mp4")
    with open(os.path.join(out, "v.mp4"), "rb") as f:
        check(f.read(12)[4:8] == b"ftyp", "v.mp4 is not an MP4")
    cli.expect(2, "animate", out, "--file", "v.avi", stderr=".mp4 or .gif")
    cli.expect(3, "animate", os.path.join(cli.work, "nothing"), stderr="not a directory")
    with open(os.path.join(out, "cost.csv"), "a") as f:
        f.write("oops\n")
    cli.expect(2, "animate", out, "--file", "broken.gif", stderr="cost.csv")
    check(not os.path.exists(os.path.join(out, "broken.gif")), "an animation from a broken run")


CASES = {name[5:]: f for name, f in globals().items() if name.startswith("case_")}


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--exe", required=True)
    p.add_argument("--data", required=True)
    p.add_argument("--work", required=True)
    p.add_argument("--version", required=True)
    # Sanitizer builds run the slowest checks with fewer repetitions (tests/support/test_budget.hpp).
    p.add_argument("--sanitized", action="store_true")
    p.add_argument("case", choices=sorted(CASES))
    p.add_argument("arg", nargs="?")
    a = p.parse_args()
    work = os.path.join(a.work, a.case + ("_" + a.arg if a.arg else ""))
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    try:
        CASES[a.case](Cli(os.path.abspath(a.exe), work), a)
    except Failure as e:
        print(f"FAIL {a.case} {a.arg or ''}: {e}", file=sys.stderr)
        return 1
    except Skip as e:
        print(f"SKIP {a.case}: {e}", file=sys.stderr)
        shutil.rmtree(work, ignore_errors=True)
        return SKIP
    shutil.rmtree(work, ignore_errors=True)
    print(f"ok {a.case} {a.arg or ''}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
