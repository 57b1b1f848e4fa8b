// SPDX-License-Identifier: GPL-3.0-or-later
// The fixed scene of the golden images: small enough to compare quickly, with
// one of everything the painter draws (cell, box and cylinder obstacles,
// footprint-blocked cells, slippery cells, a restricted zone, a target, a
// waypoint, an object, a robot with its trajectory and plan, a winning set).
#pragma once

#include <array>
#include <deque>
#include <utility>

#include "render/Scene.h"

namespace btsynth::render::testing {

// Breadth-first distance to `goal` through cells not marked bad: the layers
// of a reachability winning set.
inline std::vector<std::int32_t> layersTo(const Scene& s, Cell goal, const std::vector<bool>& bad) {
  std::vector<std::int32_t> layer(static_cast<std::size_t>(s.rows * s.cols), -1);
  std::deque<Cell> queue{goal};
  layer[s.cellIndex(goal)] = 0;
  while (!queue.empty()) {
    Cell c = queue.front();
    queue.pop_front();
    for (auto [dr, dc] : std::array<std::pair<int, int>, 4>{{{-1, 0}, {1, 0}, {0, -1}, {0, 1}}}) {
      Cell n{c.row + dr, c.col + dc};
      if (n.row < 1 || n.row > s.rows || n.col < 1 || n.col > s.cols) continue;
      std::size_t i = s.cellIndex(n);
      if (bad[i] || layer[i] >= 0) continue;
      layer[i] = layer[s.cellIndex(c)] + 1;
      queue.push_back(n);
    }
  }
  return layer;
}

inline Scene goldenScene(View view) {
  Scene s;
  s.rows = 5;
  s.cols = 6;
  s.cellSize = 1.0;
  s.width = 320;
  s.height = 240;
  s.view = view;
  s.title = view == View::Top ? "golden scene, top" : "golden scene, 3d";
  s.obstacles = {SceneObstacle::atCell({2, 2}), SceneObstacle::atCell({2, 3}),
                 SceneObstacle::atCell({4, 5}),
                 SceneObstacle::box({1.5, 1.5}, 0.8, 0.3, 30.0),  // in cell (4,2)
                 SceneObstacle::cylinder({5.5, 4.5}, 0.35)};      // in cell (1,6)
  s.blocked.assign(30, false);
  for (Cell c : {Cell{2, 2}, {2, 3}, {4, 5}, {4, 2}, {1, 6}}) s.blocked[s.cellIndex(c)] = true;
  s.slippery.assign(30, false);
  s.slippery[s.cellIndex({3, 4})] = s.slippery[s.cellIndex({3, 5})] = true;
  s.regions = {{"Z", {{4, 3}, {5, 3}}, RegionKind::Restricted},
               {"T", {{2, 6}}, RegionKind::Target},
               {"p1", {{5, 6}}, RegionKind::Other}};
  std::vector<bool> bad = s.blocked;
  bad[s.cellIndex({4, 3})] = bad[s.cellIndex({5, 3})] = true;
  s.winningLayer = layersTo(s, {2, 6}, bad);
  s.winningName = "phi1";
  s.objects = {{"O", false, "", {1, 1}}};
  SceneRobot r;
  r.name = "R";
  r.pose = {0.5, 1.3};
  r.radius = 0.3;
  r.trajectory = {{1.5, 0.5}, {0.5, 0.5}, {0.5, 1.3}};
  r.plannedPath = {{0.5, 1.3}, {0.5, 2.5}, {0.5, 4.5}};
  s.robots = {r};
  return s;
}

}  // namespace btsynth::render::testing
