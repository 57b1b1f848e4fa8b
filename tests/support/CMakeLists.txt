# SPDX-License-Identifier: GPL-3.0-or-later
# What several test folders share (README.md): child processes on pipes and
# on a pseudo-terminal, temporary directories.
add_library(btsynth_test_support STATIC Child.cpp)
target_include_directories(btsynth_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(btsynth_test_support PUBLIC util)
