# SPDX-License-Identifier: GPL-3.0-or-later
# Off-screen rendering (README.md). GL, OSMesa and EGL are dlopen()ed at run
# time: only their headers are used here, nothing GL is linked.
add_library(btsynth_render STATIC
  DrawList.cpp
  EglBackend.cpp
  Font.cpp
  GlApi.cpp
  GlDraw.cpp
  ImageCompare.cpp
  OsmesaBackend.cpp
  Painter.cpp
  Png.cpp
  Projection.cpp
  Renderer.cpp
)
target_include_directories(btsynth_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(btsynth_render PUBLIC PkgConfig::PNG ${CMAKE_DL_LIBS})
