// SPDX-License-Identifier: GPL-3.0-or-later
// Helpers shared by the world tests: cells by (row, col), masks from
// direction lists, and the abstraction as comparable plain data.
#pragma once

#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "world/GridWorld.h"

namespace btsynth::world::test {

inline Obstacle cellObstacle(int32_t row, int32_t col) {
  Obstacle o;
  o.kind = Obstacle::Kind::Cell;
  o.row = row;
  o.col = col;
  o.label = "obstacle (" + std::to_string(row) + "," + std::to_string(col) + ")";
  return o;
}

inline Obstacle boxObstacle(double x, double y, double width, double height, double yawDeg = 0) {
  Obstacle o;
  o.kind = Obstacle::Kind::Box;
  o.x = x;
  o.y = y;
  o.width = width;
  o.height = height;
  o.yawDeg = yawDeg;
  o.label = "box";
  return o;
}

inline Obstacle cylinderObstacle(double x, double y, double radius) {
  Obstacle o;
  o.kind = Obstacle::Kind::Cylinder;
  o.x = x;
  o.y = y;
  o.radius = radius;
  o.label = "cylinder";
  return o;
}

inline uint8_t mask(std::initializer_list<Dir> dirs) {
  uint8_t m = 0;
  for (Dir d : dirs) m |= dirBit(d);
  return m;
}

// Blocked cells as (row, col) pairs, in index order.
inline std::vector<std::pair<int32_t, int32_t>> blockedRowCols(const GridWorld& w) {
  std::vector<std::pair<int32_t, int32_t>> out;
  for (CellIndex c : w.blockedCells()) out.emplace_back(w.rowOf(c), w.colOf(c));
  return out;
}

// The whole abstraction: free flag and move mask per cell.
struct Snapshot {
  std::vector<bool> free;
  std::vector<uint8_t> masks;
  bool operator==(const Snapshot&) const = default;
};

inline Snapshot snapshot(const GridWorld& w) {
  Snapshot s;
  for (CellIndex c = 0; c < w.cellCount(); ++c) {
    s.free.push_back(w.isFree(c));
    s.masks.push_back(w.moveMask(c));
  }
  return s;
}

}  // namespace btsynth::world::test
