# SPDX-License-Identifier: GPL-3.0-or-later
# One folder per area; each registers its own GoogleTest executables with CTest.
include(GoogleTest)
foreach(area lang world render interpreter cli golden)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
