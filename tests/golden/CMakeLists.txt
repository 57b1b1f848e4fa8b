# SPDX-License-Identifier: GPL-3.0-or-later
# Golden transcripts: <feature>/<case>.bts beside <case>.expected (README.md).

add_library(golden_support STATIC Transcript.cpp)
target_include_directories(golden_support PUBLIC ${PROJECT_SOURCE_DIR})

add_executable(golden_support_tests TranscriptTest.cpp)
target_link_libraries(golden_support_tests PRIVATE golden_support GTest::gtest_main)
gtest_discover_tests(golden_support_tests)

if(TARGET btsynth)
  add_executable(golden_tests GoldenRunner.cpp)
  # btsynth_render: reading and comparing the pictures a case draws, and
  # probing which back ends open.
  target_link_libraries(golden_tests PRIVATE golden_support btsynth_render GTest::gtest)
  target_compile_definitions(golden_tests PRIVATE
    BTSYNTH_BINARY="$<TARGET_FILE:btsynth>"
    GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  if(TARGET btsynth_check)
    target_link_libraries(golden_tests PRIVATE btsynth_check)
    target_compile_definitions(golden_tests PRIVATE BTSYNTH_HAVE_TRACE_CHECK)
  endif()
  add_dependencies(golden_tests btsynth)
  # Listed when ctest runs, not when it is built: a new case needs no rebuild.
  # LSAN_OPTIONS only matters in sanitizer builds: Mesa's own leaks, in the
  # runner's probe and in btsynth's snapshots, would otherwise fail cases.
  gtest_discover_tests(golden_tests DISCOVERY_MODE PRE_TEST
    PROPERTIES ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0")
endif()
