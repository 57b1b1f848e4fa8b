# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(bench_tick BenchTick.cpp)
target_link_libraries(bench_tick PRIVATE btsynth_bench_support)
