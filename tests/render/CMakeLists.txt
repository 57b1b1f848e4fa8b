# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(render_tests
  FontTest.cpp
  GoldenImage.cpp
  GoldenImageTest.cpp
  ImageCompareTest.cpp
  PainterTest.cpp
  PngTest.cpp
  RendererTest.cpp
)
target_link_libraries(render_tests PRIVATE btsynth_render GTest::gtest_main)
target_compile_definitions(render_tests PRIVATE
  BTSYNTH_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden/render")
# LSAN_OPTIONS only matters in sanitizer builds: it silences Mesa's own leaks.
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0")
