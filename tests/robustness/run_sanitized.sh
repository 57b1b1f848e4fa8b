#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# CI's sanitizer run (docs/robustness.md): the whole suite built with
# AddressSanitizer and UndefinedBehaviorSanitizer. Any report fails a test:
# UBSan aborts (-fno-sanitize-recover), ASan and LeakSanitizer exit non-zero.
#   run_sanitized.sh [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
build="${1:-$root/build-asan}"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBTSYNTH_SANITIZE=ON \
  -DBTSYNTH_BENCH=OFF > /dev/null
cmake --build "$build" -j2
# detect_stack_use_after_return is off by default in GCC 12's ASan; the
# suite is small enough to afford it. print_stacktrace: UBSan's reports.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_stack_use_after_return=1:strict_string_checks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1}"
ctest --test-dir "$build" --output-on-failure -j2
