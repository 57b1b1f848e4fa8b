# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(bench_synthesis BenchSynthesis.cpp)
target_link_libraries(bench_synthesis PRIVATE btsynth_bench_support)
