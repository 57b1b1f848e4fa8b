# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(check_tests
  AtomTextTest.cpp
  GridRulesTest.cpp
  AgentRulesTest.cpp
  MissionCheckTest.cpp
  PropertyTest.cpp
  TraceParseTest.cpp
)
target_link_libraries(check_tests PRIVATE btsynth_check GTest::gtest_main)
target_compile_definitions(check_tests PRIVATE CHECK_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(check_tests)
