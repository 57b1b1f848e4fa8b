# SPDX-License-Identifier: GPL-3.0-or-later
# Limits, runtime errors, Ctrl-C and kills (README.md). The tests that need
# the real binary are compiled only when `btsynth` is a target.
add_executable(robustness_tests
  FuzzRegressionTest.cpp
  InterruptTest.cpp
  LimitsTest.cpp
  RuntimeErrorTest.cpp)
target_include_directories(robustness_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(robustness_tests PRIVATE btsynth_fuzz_targets btsynth_interpreter btsynth_check
                                               btsynth_test_support GTest::gtest_main)
target_compile_definitions(robustness_tests PRIVATE BTSYNTH_FUZZ_DIR="${PROJECT_SOURCE_DIR}/tests/fuzz")
if(TARGET btsynth)
  target_compile_definitions(robustness_tests PRIVATE BTSYNTH_BINARY="$<TARGET_FILE:btsynth>")
  add_dependencies(robustness_tests btsynth)
endif()
# LSAN_OPTIONS only matters in sanitizer builds: Mesa leaks in the snapshot test.
gtest_discover_tests(robustness_tests DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 120
             ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0")
