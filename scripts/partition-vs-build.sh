#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# `hovcov-sim partition` of 10^5 sites read from a CSV file (agents.file), writing the JSON,
# against BM_OrderK/100000/2 (the diagram build alone), in one run: wall time, CPU time
# (user + sys) and peak resident memory of each whole process, RUNS times alternately, medians.
# Targets (issue 24): partition wall <= 2x BM_OrderK's time, peak memory <= 1.5x the bench
# process's. Usage: scripts/partition-vs-build.sh [BUILD_DIR] [RUNS]
set -euo pipefail
build=${1:-build/release}
runs=${2:-3}
sim=$build/hovcov-sim
bench=$build/tests/hovcov-bench
for exe in "$sim" "$bench" /usr/bin/time; do
  [[ -x $exe ]] || { echo "missing $exe (build hovcov-sim and hovcov-bench; apt-get install time)" >&2; exit 2; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

python3 - "$work/positions.csv" <<'PY'
import random, sys
r = random.Random(20261214)
with open(sys.argv[1], "w") as f:
    f.write("x,y\n")
    f.writelines(f"{r.random()!r},{r.random()!r}\n" for _ in range(100000))
PY
cat > "$work/scenario.yaml" <<'YAML'
region:
  polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]
order: 2
agents:
  file: positions.csv
YAML

# One measured process: prints "wall user sys maxrss_kib".
measure() { /usr/bin/time -f "%e %U %S %M" -o "$work/time" "$@" > "$work/stdout" 2> /dev/null; cat "$work/time"; }

: > "$work/p"; : > "$work/b"
for ((i = 0; i < runs; ++i)); do
  measure "$bench" --benchmark_filter='^BM_OrderK/100000/2$' --benchmark_format=json >> "$work/b"
  python3 -c 'import json,sys; b=json.load(open(sys.argv[1]))["benchmarks"][0]; print(b["real_time"]/1e3, b["cpu_time"]/1e3)' \
    "$work/stdout" >> "$work/bt"
  measure "$sim" partition "$work/scenario.yaml" --json "$work/partition.json" >> "$work/p"
done
python3 - "$work/p" "$work/b" "$work/bt" "$(stat -c %s "$work/partition.json")" <<'PY'
import statistics as st, sys
rows = lambda f: [list(map(float, l.split())) for l in open(f) if l.strip()]
p, b, bt = rows(sys.argv[1]), rows(sys.argv[2]), rows(sys.argv[3])
med = lambda xs, i: st.median(x[i] for x in xs)
pw, pc, pm = med(p, 0), st.median(x[1] + x[2] for x in p), med(p, 3)
bw, bc, bm = med(b, 0), st.median(x[1] + x[2] for x in b), med(b, 3)
ow, oc = med(bt, 0), med(bt, 1)
print(f"runs: {len(p)}; partition JSON: {int(sys.argv[4]) / 2**20:.1f} MiB")
print(f"BM_OrderK/100000/2: {ow:.3f} s real, {oc:.3f} s CPU (its process: {bw:.2f} s wall, {bc:.2f} s CPU, {bm / 1024:.0f} MiB peak)")
print(f"hovcov-sim partition: {pw:.2f} s wall, {pc:.2f} s CPU, {pm / 1024:.0f} MiB peak")
print(f"time: partition wall / BM_OrderK real = {pw / ow:.2f}x (target <= 2); "
      f"process CPU / bench process CPU = {pc / bc:.2f}x")
print(f"memory: partition peak / bench peak = {pm / bm:.2f}x (target <= 1.5)")
PY
