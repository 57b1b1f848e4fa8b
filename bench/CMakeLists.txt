# SPDX-License-Identifier: GPL-3.0-or-later
# Google Benchmark executables, one per area (bench/README.md).
foreach(area world winning synthesis tick render endtoend)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
