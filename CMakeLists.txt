# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.20)
project(btsynth VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(BTSYNTH_TESTS "Build the test suite" ON)
option(BTSYNTH_BENCH "Build the Google Benchmark suite" ON)
option(BTSYNTH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

# Designated initializers may leave members at their defaults (C++20 style).
add_compile_options(-Wall -Wextra -Wno-unused-parameter -Wno-missing-field-initializers)
if(BTSYNTH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Dependencies: Debian packages only, found the CMake way.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fcl 0.7 REQUIRED)          # its config wants octomap installed
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)           # the winning set runs two attractors at once
find_package(PkgConfig REQUIRED)
pkg_check_modules(READLINE REQUIRED IMPORTED_TARGET readline)
# OSMesa and EGL are loaded with dlopen at run time (render/README.md); only
# their headers are needed here, so the binary starts where Mesa lacks them.
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)

add_subdirectory(lang)
add_subdirectory(world)
add_subdirectory(render)
add_subdirectory(interpreter)

if(BTSYNTH_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(BTSYNTH_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
