# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(world_tests
  AbstractionTest.cpp
  GridTest.cpp
  IncrementalTest.cpp
  QueryTest.cpp
  TilesTest.cpp
)
target_link_libraries(world_tests PRIVATE btsynth_world GTest::gtest_main)
gtest_discover_tests(world_tests)
