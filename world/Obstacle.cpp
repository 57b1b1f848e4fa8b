// SPDX-License-Identifier: GPL-3.0-or-later
#include "world/Obstacle.h"

#include <cassert>
#include <cmath>
#include <numbers>

namespace btsynth::world {

ObstacleShape resolveShape(const Obstacle& o, const GridSpec& grid) {
  ObstacleShape s;
  switch (o.kind) {
    case Obstacle::Kind::Cell: {
      assert(o.row >= 1 && o.row <= grid.rows && o.col >= 1 && o.col <= grid.cols);
      const double h = grid.cellSize;
      s.kind = ObstacleShape::Kind::Box;
      s.centre = {(o.col - 0.5) * h, (grid.rows - o.row + 0.5) * h};
      s.halfExtent = {0.5 * h, 0.5 * h};
      break;
    }
    case Obstacle::Kind::Box:
      assert(o.width > 0 && o.height > 0);
      s.kind = ObstacleShape::Kind::Box;
      s.centre = {o.x, o.y};
      s.halfExtent = {0.5 * o.width, 0.5 * o.height};
      s.yawRad = o.yawDeg * std::numbers::pi / 180.0;
      break;
    case Obstacle::Kind::Cylinder:
      assert(o.radius > 0);
      s.kind = ObstacleShape::Kind::Disk;
      s.centre = {o.x, o.y};
      s.radius = o.radius;
      break;
  }
  return s;
}

Aabb2 shapeBounds(const ObstacleShape& s) {
  Eigen::Vector2d half;
  if (s.kind == ObstacleShape::Kind::Disk) {
    half = {s.radius, s.radius};
  } else if (s.yawRad == 0) {
    // Kept apart so cell obstacles get bounds with no rounding at all.
    half = s.halfExtent;
  } else {
    const double c = std::abs(std::cos(s.yawRad)), n = std::abs(std::sin(s.yawRad));
    half = {c * s.halfExtent.x() + n * s.halfExtent.y(), n * s.halfExtent.x() + c * s.halfExtent.y()};
  }
  return {s.centre - half, s.centre + half};
}

double shapeBoundingRadius(const ObstacleShape& s) {
  return s.kind == ObstacleShape::Kind::Disk ? s.radius : s.halfExtent.norm();
}

}  // namespace btsynth::world
