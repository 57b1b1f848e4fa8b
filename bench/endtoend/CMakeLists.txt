# SPDX-License-Identifier: GPL-3.0-or-later
# Times the btsynth executable itself, so only where it is built.
if(TARGET btsynth)
  add_executable(bench_endtoend BenchEndToEnd.cpp)
  target_link_libraries(bench_endtoend PRIVATE btsynth_bench_support util)
  target_compile_definitions(bench_endtoend PRIVATE BTSYNTH_BINARY="$<TARGET_FILE:btsynth>"
                                                    BTSYNTH_SAMPLES="${PROJECT_SOURCE_DIR}/samples")
  add_dependencies(bench_endtoend btsynth)
endif()
