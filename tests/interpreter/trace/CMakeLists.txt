# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(trace_tests TraceRoundTripTest.cpp GoldenTraceTest.cpp)
target_link_libraries(trace_tests PRIVATE btsynth_trace btsynth_check btsynth_interpreter GTest::gtest_main)
target_compile_definitions(trace_tests PRIVATE BTSYNTH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(trace_tests)
