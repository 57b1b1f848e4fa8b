#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# bench_smoke: runs each benchmark executable given, in its quick mode
# (BTSYNTH_BENCH_SMOKE=1: tiny sizes, one short iteration, the baseline
# equality checks on). Fails on the first one that fails.
set -e
for exe in "$@"; do
  echo "== $exe"
  BTSYNTH_BENCH_SMOKE=1 "$exe" --benchmark_repetitions=1
done
echo "bench_smoke: $# benchmark executables passed"
