// SPDX-License-Identifier: GPL-3.0-or-later
// Maps world metres to image pixels for the two views, fitted to a viewport.
// The projection runs on the CPU so the painter can place screen-space labels
// at projected points and the GL side needs no matrices of its own.
#pragma once

#include "render/DrawList.h"
#include "render/Scene.h"

namespace btsynth::render {

// A pixel rectangle, x0 <= x1 and y0 <= y1, y down.
struct Viewport {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

class Projection {
 public:
  // Plan view: north (row 1) up, square cells, centred in the viewport.
  static Projection top(const Scene& scene, Viewport viewport);
  // Orthographic 3-D view from the south-west, looking down at 55 degrees,
  // fitted so that the ground and solids up to `maxHeight` metres fit.
  static Projection oblique(const Scene& scene, Viewport viewport, double maxHeight);

  ScreenPoint apply(double x, double y, double z = 0.0) const;
  ScreenPoint apply(Point2 p, double z = 0.0) const { return apply(p.x, p.y, z); }
  // Pixels per metre on the ground, across the screen.
  double scale() const { return scale_; }

 private:
  bool oblique_ = false;
  double scale_ = 1.0;
  double originX_ = 0.0, originY_ = 0.0;  // screen position of the world origin
  double worldHeight_ = 0.0;              // rows * cellSize, for the top view's flip
  double cosYaw_ = 1.0, sinYaw_ = 0.0, cosElev_ = 1.0, sinElev_ = 0.0;
  double depthMin_ = 0.0, depthSpan_ = 1.0;
};

}  // namespace btsynth::render
