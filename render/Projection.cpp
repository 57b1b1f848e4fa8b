// SPDX-License-Identifier: GPL-3.0-or-later
#include "render/Projection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace btsynth::render {
namespace {

constexpr double kYawDeg = 20.0;        // turns the grid so both axes recede
constexpr double kElevationDeg = 55.0;  // high enough to see into corridors

double degrees(double d) { return d * std::numbers::pi / 180.0; }

}  // namespace

Projection Projection::top(const Scene& scene, Viewport vp) {
  Projection p;
  double worldW = scene.cols * scene.cellSize, worldH = scene.rows * scene.cellSize;
  // A viewport squeezed to nothing still gets a positive scale, never a mirror.
  p.scale_ = std::max(1e-6, std::min((vp.x1 - vp.x0) / worldW, (vp.y1 - vp.y0) / worldH));
  p.worldHeight_ = worldH;
  // Whole-pixel origin so cell edges land on the same pixels in every frame.
  p.originX_ = std::floor(vp.x0 + ((vp.x1 - vp.x0) - worldW * p.scale_) / 2.0);
  p.originY_ = std::floor(vp.y0 + ((vp.y1 - vp.y0) - worldH * p.scale_) / 2.0);
  return p;
}

Projection Projection::oblique(const Scene& scene, Viewport vp, double maxHeight) {
  Projection p;
  p.oblique_ = true;
  p.cosYaw_ = std::cos(degrees(kYawDeg));
  p.sinYaw_ = std::sin(degrees(kYawDeg));
  p.cosElev_ = std::cos(degrees(kElevationDeg));
  p.sinElev_ = std::sin(degrees(kElevationDeg));
  p.scale_ = 1.0;
  double worldW = scene.cols * scene.cellSize, worldH = scene.rows * scene.cellSize;
  // Project the bounding box at unit scale, then scale and centre it.
  double uMin = std::numeric_limits<double>::max(), uMax = -uMin, vMin = uMin, vMax = -uMin;
  double dMin = uMin, dMax = -uMin;
  for (double x : {0.0, worldW})
    for (double y : {0.0, worldH})
      for (double z : {0.0, maxHeight}) {
        ScreenPoint s = p.apply(x, y, z);
        uMin = std::min(uMin, double(s.x));
        uMax = std::max(uMax, double(s.x));
        vMin = std::min(vMin, double(s.y));
        vMax = std::max(vMax, double(s.y));
        double ry = p.sinYaw_ * x + p.cosYaw_ * y;
        double d = ry * p.cosElev_ - z * p.sinElev_;
        dMin = std::min(dMin, d);
        dMax = std::max(dMax, d);
      }
  p.scale_ =
      std::max(1e-6, std::min((vp.x1 - vp.x0) / (uMax - uMin), (vp.y1 - vp.y0) / (vMax - vMin)));
  p.originX_ =
      std::floor(vp.x0 + ((vp.x1 - vp.x0) - (uMax - uMin) * p.scale_) / 2.0 - uMin * p.scale_);
  p.originY_ =
      std::floor(vp.y0 + ((vp.y1 - vp.y0) - (vMax - vMin) * p.scale_) / 2.0 - vMin * p.scale_);
  // Pad the depth range so solids slightly outside the box stay unclipped.
  double pad = (dMax - dMin) * 0.25 + 1e-6;
  p.depthMin_ = dMin - pad;
  p.depthSpan_ = (dMax - dMin) + 2 * pad;
  return p;
}

ScreenPoint Projection::apply(double x, double y, double z) const {
  if (!oblique_) {
    return {static_cast<float>(originX_ + x * scale_),
            static_cast<float>(originY_ + (worldHeight_ - y) * scale_), 0.0f};
  }
  // Rotate about z, then look along +y' tilted down by the elevation.
  double rx = cosYaw_ * x - sinYaw_ * y;
  double ry = sinYaw_ * x + cosYaw_ * y;
  double up = ry * sinElev_ + z * cosElev_;
  double depth = ry * cosElev_ - z * sinElev_;
  return {static_cast<float>(originX_ + rx * scale_), static_cast<float>(originY_ - up * scale_),
          static_cast<float>(-1.0 + 2.0 * (depth - depthMin_) / depthSpan_)};
}

}  // namespace btsynth::render
