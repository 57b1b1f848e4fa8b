# SPDX-License-Identifier: GPL-3.0-or-later
# The command line, the prompt and the help text (README.md).

# The real driver, prompt and readline over a fake runner, for the
# pseudo-terminal tests; it needs nothing from the interpreter core.
add_library(cli_fake_runner STATIC FakeRunner.cpp)
target_link_libraries(cli_fake_runner PUBLIC btsynth_cli)
add_executable(cli_fake_prompt FakePromptMain.cpp)
target_link_libraries(cli_fake_prompt PRIVATE cli_fake_runner)

add_executable(cli_tests
  ColourTest.cpp
  CommandLineTest.cpp
  DriverTest.cpp
  HistoryFileTest.cpp
  PtyTest.cpp
  ReplTest.cpp
  ScriptFileTest.cpp)
target_link_libraries(cli_tests PRIVATE cli_fake_runner btsynth_test_support GTest::gtest_main)
target_compile_definitions(cli_tests PRIVATE
  BTSYNTH_FAKE_PROMPT="$<TARGET_FILE:cli_fake_prompt>")
add_dependencies(cli_tests cli_fake_prompt)
if(TARGET btsynth)
  target_compile_definitions(cli_tests PRIVATE BTSYNTH_BINARY="$<TARGET_FILE:btsynth>")
  add_dependencies(cli_tests btsynth)
endif()
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 30)
