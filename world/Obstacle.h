// SPDX-License-Identifier: GPL-3.0-or-later
// Obstacles as the language writes them (plain data, world frame metres) and
// their resolved 2-D shape: every obstacle is a box or a disk in the plane,
// extruded through z in [-1, 1] when it becomes FCL geometry.
#pragma once

#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "world/Grid.h"

namespace btsynth::world {

struct Obstacle {
  enum class Kind { Cell, Box, Cylinder } kind = Kind::Cell;
  int32_t row = 0, col = 0;                  // Kind::Cell: a whole cell (1-based)
  double x = 0, y = 0;                       // Box/Cylinder centre
  double width = 0, height = 0, yawDeg = 0;  // Box: extent along x, y before yaw
  double radius = 0;                         // Cylinder
  std::string label;                         // for messages, e.g. "obstacle (2,2)"
};

// Ids are handed out in order and never reused, so a message naming an
// obstacle stays true after others are removed.
using ObstacleId = uint32_t;

// An axis-aligned box in the plane.
struct Aabb2 {
  Eigen::Vector2d lo{0, 0};
  Eigen::Vector2d hi{0, 0};

  bool overlaps(const Aabb2& o) const {
    return lo.x() <= o.hi.x() && o.lo.x() <= hi.x() && lo.y() <= o.hi.y() && o.lo.y() <= hi.y();
  }
  Aabb2 inflated(double pad) const { return {lo.array() - pad, hi.array() + pad}; }
};

// The 2-D shape of an obstacle: a Cell is a box covering its cell exactly.
struct ObstacleShape {
  enum class Kind { Box, Disk } kind = Kind::Box;
  Eigen::Vector2d centre{0, 0};
  Eigen::Vector2d halfExtent{0, 0};   // Box, before yaw
  double yawRad = 0;                  // Box
  double radius = 0;                  // Disk
};

// Asserts the obstacle is well formed for `grid` (positive sizes, a Cell
// inside the grid): the interpreter rejects bad input before it gets here.
ObstacleShape resolveShape(const Obstacle& o, const GridSpec& grid);

// The exact bounding box of the shape (a yawed box's rotated corners).
Aabb2 shapeBounds(const ObstacleShape& s);

// Radius of the smallest disk about `s.centre` that holds the shape.
double shapeBoundingRadius(const ObstacleShape& s);

}  // namespace btsynth::world
