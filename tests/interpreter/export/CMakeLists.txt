# SPDX-License-Identifier: GPL-3.0-or-later
# export bt / export world through a real Session (README.md). The XML is
# read back with expat (Debian: libexpat1-dev); Graphviz's parser and `dot`
# check the DOT where they are installed (libgraphviz-dev, graphviz).
find_package(EXPAT REQUIRED)
add_executable(export_tests ExportTest.cpp ReplayExportTest.cpp XmlDom.cpp)
target_link_libraries(export_tests PRIVATE btsynth_interpreter EXPAT::EXPAT nlohmann_json::nlohmann_json
                      GTest::gtest_main)
target_compile_definitions(export_tests PRIVATE
  EXPORT_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp"
  BTSYNTH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Only libcgraph, which the DOT check reads with: libgvc stays unlinked, so the
# drawing tests load it the way btsynth does (dlopen, bt/DotRender.cpp).
if(TARGET PkgConfig::GVC)
  pkg_check_modules(CGRAPH QUIET IMPORTED_TARGET libcgraph)
endif()
if(TARGET PkgConfig::CGRAPH)
  target_link_libraries(export_tests PRIVATE PkgConfig::CGRAPH)
  target_compile_definitions(export_tests PRIVATE BTSYNTH_TEST_CGRAPH)
endif()
find_program(DOT_EXECUTABLE dot)
if(DOT_EXECUTABLE)
  target_compile_definitions(export_tests PRIVATE DOT_EXECUTABLE="${DOT_EXECUTABLE}")
endif()
# LSAN_OPTIONS only matters in sanitizer builds: fontconfig's cache, made
# by Graphviz's pango plugin, lives as long as the process.
gtest_discover_tests(export_tests
  PROPERTIES ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0")
