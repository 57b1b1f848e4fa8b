# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(session_tests AtomicityTest.cpp SaveTest.cpp SessionPropertyTest.cpp)
target_link_libraries(session_tests PRIVATE btsynth_interpreter btsynth_check GTest::gtest_main)
gtest_discover_tests(session_tests DISCOVERY_TIMEOUT 60)
