# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(bench_render BenchRender.cpp)
target_link_libraries(bench_render PRIVATE btsynth_render benchmark::benchmark)
