# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(bench_winning BenchWinning.cpp)
target_link_libraries(bench_winning PRIVATE btsynth_bench_support)
