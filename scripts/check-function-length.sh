#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Lists every function in src/ longer than MAX lines (default 150), as measured by Universal
# Ctags (its `end` field: from the line of the function's name to its closing brace; lambdas
# count towards the function that holds them). Exits 1 when there is one.
#   bash scripts/check-function-length.sh [MAX]
set -euo pipefail
cd "$(dirname "$0")/.."
max=${1:-150}
long=$(ctags -x --kinds-C++=f --fields=+ne --_xformat="%{input}:%{line}:%{end}:%N" -R src |
  awk -F: -v max="$max" '{ n = $3 - $2 + 1; if (n > max) print n " lines: " $1 ":" $2 " " $4 }' | sort -rn)
if [ -n "$long" ]; then
  echo "check-function-length: functions longer than $max lines:" >&2
  echo "$long" >&2
  exit 1
fi
echo "check-function-length: no function in src/ is longer than $max lines"
