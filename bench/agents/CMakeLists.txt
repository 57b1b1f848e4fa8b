# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(bench_agents BenchFrozenLake.cpp)
target_link_libraries(bench_agents PRIVATE btsynth_bench_support)
target_compile_definitions(bench_agents PRIVATE BTSYNTH_BENCH_AGENTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
