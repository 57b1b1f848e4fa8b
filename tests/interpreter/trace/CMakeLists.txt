# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(trace_tests TraceRoundTripTest.cpp)
target_link_libraries(trace_tests PRIVATE btsynth_trace btsynth_check GTest::gtest_main)
gtest_discover_tests(trace_tests)
