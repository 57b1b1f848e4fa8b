# SPDX-License-Identifier: GPL-3.0-or-later
# The interpreter core: fixpoints, synthesis, the BT engine and execution
# (tests/interpreter/core/README.md).
add_executable(core_tests
  BruteForce.cpp
  FixpointTest.cpp
  AttractorTest.cpp
  FixpointPropertyTest.cpp
  EngineTest.cpp
  SynthesisTest.cpp
  StateFormulaTest.cpp
  SimTimeTest.cpp
  UnrealizableTest.cpp
  ExecutionTest.cpp
  MissionPropertyTest.cpp
  ExactGameTest.cpp
  ProductGameTest.cpp
  AgentGameTest.cpp
  AgentPlanTest.cpp
)
target_link_libraries(core_tests PRIVATE btsynth_interpreter GTest::gtest_main)
target_compile_definitions(core_tests PRIVATE
  CORE_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}"
  CORE_TEST_SAMPLES="${PROJECT_SOURCE_DIR}/samples"
  BTSYNTH_BENCH_AGENTS_DIR="${PROJECT_SOURCE_DIR}/bench/agents")
gtest_discover_tests(core_tests)
