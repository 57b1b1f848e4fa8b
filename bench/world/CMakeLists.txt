# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(bench_world BenchWorld.cpp)
target_link_libraries(bench_world PRIVATE btsynth_world benchmark::benchmark)
