# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(bench_online BenchOnline.cpp)
target_link_libraries(bench_online PRIVATE btsynth_interpreter benchmark::benchmark)
