#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Instructions per OrderKDiagram built from numpy, by callgrind, beside the C++ build's count
# (scripts/count-instructions.sh ok N K): figures that do not move with the machine's load.
#   bash python/bench/count_python_instructions.sh N K [REPS]
# Prints three counts per build, one thread each: the C++ driver (jemalloc, as hovcov-bench),
# Python with its own allocator (glibc malloc), and Python with jemalloc preloaded under the
# C++ programs' options. The sites are io::random_points_in(unit square, N, seed 1) on both sides.
set -euo pipefail
cd "$(dirname "$0")/../.."
n=$1 k=$2 reps=${3:-3}
python=${PYTHON:-/usr/bin/python3}
jemalloc=${JEMALLOC:-$(ldconfig -p | awk '/libjemalloc.so.2 / {print $NF; exit}')}
script=$(mktemp --suffix=.py)
trap 'rm -f "$script"' EXIT
cat >"$script" <<PY
import sys
sys.path.insert(0, "build/release/python")
import hovcov
s = hovcov.parse_scenario("region: {polygon: [[0, 0], [1, 0], [1, 1], [0, 1]]}\norder: $k\n"
                          "agents: {random: {count: $n, seed: 1}}\n")
sites, region = s.positions, s.region  # each access converts: outside the loop
for _ in range(int(sys.argv[1])):
    hovcov.OrderKDiagram(sites, region, $k, threads=1)
PY
count() { valgrind --tool=callgrind --callgrind-out-file=/dev/null "$@" 2>&1 | awk '/Collected/ {print $NF}'; }
per_build() {  # the REPS run less the REPS = 0 run (interpreter start, import, sites)
  local base total
  base=$(count "$@" 0)
  total=$(count "$@" "$reps")
  echo $(( (total - base) / reps ))
}
bash scripts/count-instructions.sh ok "$n" "$k" "$reps" 1
echo "python (glibc malloc) n=$n k=$k: $(per_build "$python" "$script") instructions per build"
echo "python (jemalloc preloaded) n=$n k=$k: $(LD_PRELOAD=$jemalloc MALLOC_CONF=dirty_decay_ms:-1,muzzy_decay_ms:-1 \
  per_build "$python" "$script") instructions per build"
