#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Instructions per build, by callgrind, for figures that do not move with the machine's load:
#   bash scripts/count-instructions.sh MODE N K [REPS] [THREADS]   (MODE: dt | ok | warm | sim | brute)
# e.g. ratio per order-2 cell to Delaunay per site at n = 10^4:
#   bash scripts/count-instructions.sh ok 10000 2  and  bash scripts/count-instructions.sh dt 10000 1
#   bash scripts/count-instructions.sh warm 50 2   (a simulation step whose triangulations all certify)
#   bash scripts/count-instructions.sh sim 50 2    (the same in the previous step's storage, as simulate builds)
# Needs valgrind and build/release/tests/hovcov-icount (or HOVCOV_ICOUNT=path). Prints instructions per repetition
# (a REPS = 0 run, which builds the sites and loads the libraries, is subtracted). Refuses the
# count when the build under valgrind took the exact path (see below): use the paired benchmarks.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=$1 n=$2 k=$3 reps=${4:-3} threads=${5:-1}
exe=${HOVCOV_ICOUNT:-build/release/tests/hovcov-icount}
run() { valgrind --tool=callgrind --callgrind-out-file=/dev/null "$exe" "$mode" "$n" "$k" "$1" "$threads" 2>&1; }
base_run=$(run 0)
total_run=$(run "$reps")
# Under valgrind the SSE rounding mode stays round-to-nearest, so intervals are not conservative
# and a certified level can fall back to the exact path where a native build does not (from
# order 3 at 10^4 sites): such a count is not the native build's, so it is refused.
if fallback=$(grep '^exact levels' <<<"$total_run"); then
  echo "$mode n=$n k=$k: under valgrind the build took the exact path ($fallback); no count" >&2
  exit 1
fi
base=$(awk '/Collected/ {print $NF}' <<<"$base_run")
total=$(awk '/Collected/ {print $NF}' <<<"$total_run")
echo "$mode n=$n k=$k threads=$threads: $(( (total - base) / reps )) instructions per build"
