// SPDX-License-Identifier: GPL-3.0-or-later
// Turns a Scene into a DrawList: the layout (title bar, world, legend) and every
// layer of the picture, in drawing order. Pure CPU work, no GL, so it is tested
// without a context and both back ends draw exactly the same triangles.
#pragma once

#include <string>
#include <vector>

#include "render/DrawList.h"
#include "render/Projection.h"
#include "render/Scene.h"

namespace btsynth::render {

// Image sizes a snapshot may have, inclusive.
inline constexpr int kMinImageSide = 16;
inline constexpr int kMaxImageSide = 8192;

// Where things went, for tests and for callers that annotate the image.
struct PaintLayout {
  Viewport world;  // the rectangle the world was fitted into
  double pixelsPerMetre = 0.0;
  std::string title;  // as drawn: shrunk, or cut with "..."
  bool legendShown = false;
  Viewport legend;
  std::vector<std::string> legendLabels;  // in drawing order
};

struct PaintResult {
  bool ok = false;
  std::string error;  // "scene: region 'RZ1' cell (8,2) is outside the 7x9 grid"
  DrawList drawList;
  PaintLayout layout;
};

// Checks what the painter relies on (layer sizes, cells inside the grid, image
// size); returns the first problem, or "" when the scene can be painted.
std::string validateScene(const Scene& scene);

PaintResult paintScene(const Scene& scene);

}  // namespace btsynth::render
