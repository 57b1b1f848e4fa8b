#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Regenerates docs/performance.md's tables: builds the benchmarks in a
# Release tree (default build-perf) and runs them; each prints its table
# (markdown) after the Google Benchmark output. BTSYNTH_BENCH_HUGE=1 adds
# the 10 000 x 10 000 rows. Usage: bench/table2.sh [BUILD_DIR]
set -e
src=$(cd "$(dirname "$0")/.." && pwd)
dir=${1:-$src/build-perf}
cmake -S "$src" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DBTSYNTH_BENCH=ON >/dev/null
cmake --build "$dir" -j2 --target bench_winning bench_synthesis bench_tick bench_endtoend
for b in winning/bench_winning synthesis/bench_synthesis tick/bench_tick endtoend/bench_endtoend; do
  "$dir/bench/$b" --benchmark_color=false
done
