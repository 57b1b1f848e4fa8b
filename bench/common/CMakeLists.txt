# SPDX-License-Identifier: GPL-3.0-or-later
add_library(btsynth_bench_support STATIC Scenario.cpp Literal.cpp Table.cpp)
target_include_directories(btsynth_bench_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(btsynth_bench_support PUBLIC btsynth_interpreter benchmark::benchmark)
target_compile_definitions(btsynth_bench_support PUBLIC BTSYNTH_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples")
