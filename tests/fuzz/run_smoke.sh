#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# CI's fuzz smoke run (README.md): builds the libFuzzer targets with clang,
# replays the committed corpora and regression inputs, then fuzzes each
# target for a fixed time. Fails on any crash, leak, timeout or OOM.
#   run_smoke.sh [BUILD_DIR] [SECONDS_PER_TARGET]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${1:-$root/build-fuzz}"
seconds="${2:-60}"

CC=clang CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DBTSYNTH_SANITIZE=ON -DBTSYNTH_FUZZ=ON -DBTSYNTH_BENCH=OFF > /dev/null
cmake --build "$build" -j2 --target fuzz_all

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
status=0
total=0
for target in parser interpreter trace_check; do
  bin="$build/tests/fuzz/fuzz_$target"
  dict="$here/btsynth.dict"
  [ "$target" = trace_check ] && dict="$here/trace.dict"
  # New inputs go to a scratch copy: the committed corpus stays as it is.
  mkdir -p "$work/$target"
  cp "$here/corpus/$target"/* "$work/$target/"
  regressions=()
  [ -d "$here/regressions/$target" ] && regressions=("$here/regressions/$target")
  log="$work/$target.log"
  # -timeout: one input slower than 10 s is a hang. -rss_limit_mb: an OOM.
  if ! "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -dict="$dict" \
       -print_final_stats=1 -artifact_prefix="$work/$target-" \
       "$work/$target" "${regressions[@]}" > "$log" 2>&1; then
    echo "fuzz_$target: FAILED"
    tail -n 60 "$log"
    ls "$work/$target-"* 2>/dev/null || true
    status=1
    continue
  fi
  runs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")"
  total=$((total + ${runs:-0}))
  echo "fuzz_$target: ${runs:-?} executions in ${seconds} s, no crash"
done
echo "fuzz smoke: $total executions in all"
exit $status
