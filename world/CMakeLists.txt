# SPDX-License-Identifier: GPL-3.0-or-later
# The grid world abstraction over FCL geometry (world/README.md). FCL stays
# private: only CollisionScene.cpp includes it.
add_library(btsynth_world STATIC
  CollisionScene.cpp
  GridWorld.cpp
  LargeArray.cpp
  Obstacle.cpp
  Tiles.cpp
)
target_include_directories(btsynth_world PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(btsynth_world PUBLIC Eigen3::Eigen PRIVATE fcl)
