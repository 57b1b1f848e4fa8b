# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(lang_tests
  ClassifierTest.cpp
  DiagnosticTest.cpp
  ExamplesTest.cpp
  FormulaTest.cpp
  HelpTextTest.cpp
  LexerTest.cpp
  LimitsTest.cpp
  ParserTest.cpp
  PropertyTest.cpp
  RecoveryTest.cpp
)
target_link_libraries(lang_tests PRIVATE btsynth_lang GTest::gtest_main)
# The spec's examples are read where they live, and the copies in samples/
# are checked too, so that neither drifts.
target_compile_definitions(lang_tests PRIVATE
  BTSYNTH_SPEC_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/../shared/spec/examples"
  BTSYNTH_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples"
  BTSYNTH_FUZZ_DICT="${PROJECT_SOURCE_DIR}/tests/fuzz/btsynth.dict")
gtest_discover_tests(lang_tests)
