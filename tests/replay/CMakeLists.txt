# SPDX-License-Identifier: GPL-3.0-or-later
# The replay page (interpreter/export/ReplayPage.html) in a real browser:
# headless Chromium driven over W3C WebDriver by a standard-library Python
# script (README.md here). Skipped (exit 77) without chromium/chromedriver.
if(NOT TARGET btsynth)
  return()
endif()
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  set(replay_python ${Python3_EXECUTABLE})
else()
  find_program(replay_python NAMES python3)
endif()
if(NOT replay_python)
  message(STATUS "replay.browser: no python3, the test is not registered")
  return()
endif()
add_test(NAME replay.browser
         COMMAND ${replay_python} ${CMAKE_CURRENT_SOURCE_DIR}/replay_browser_test.py
                 --btsynth $<TARGET_FILE:btsynth>
                 --samples ${PROJECT_SOURCE_DIR}/samples
                 --golden ${CMAKE_CURRENT_SOURCE_DIR}/golden
                 --out ${CMAKE_CURRENT_BINARY_DIR}/out
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(replay.browser PROPERTIES
                     SKIP_RETURN_CODE 77
                     LABELS browser
                     TIMEOUT 600)
