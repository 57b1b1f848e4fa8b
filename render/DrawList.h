// SPDX-License-Identifier: GPL-3.0-or-later
// The painter's output: coloured triangles in image pixels, grouped into passes
// that differ only in depth handling. Keeping this free of GL lets the painter
// be tested without a context and lets both back ends share one submit path.
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "render/Image.h"

namespace btsynth::render {

// x right and y down in pixels; z is depth in [-1, 1], smaller is nearer.
struct ScreenPoint {
  float x = 0.0f;
  float y = 0.0f;
  float z = 0.0f;
};

struct Vertex {
  float x, y, z;
  std::uint8_t r, g, b, a;
};

enum class DepthMode {
  None,    // overlays (labels, legend): no depth test, no depth writes
  Ground,  // the 3-D view's ground: always drawn, writes depth for the solids
  Solid,   // extruded obstacles and robots: nearest surface wins
};

struct DrawPass {
  DepthMode depth = DepthMode::None;
  std::vector<Vertex> triangles;  // three vertices per triangle
};

struct DrawList {
  int width = 0;
  int height = 0;
  Rgba background{255, 255, 255, 255};
  std::vector<DrawPass> passes;

  std::size_t triangleCount() const;
};

// Appends primitives in drawing order; a change of depth mode opens a pass.
class DrawListBuilder {
 public:
  DrawListBuilder(int width, int height, Rgba background);

  void setDepth(DepthMode mode);
  void triangle(ScreenPoint a, ScreenPoint b, ScreenPoint c, Rgba colour);
  void convexPolygon(const std::vector<ScreenPoint>& points, Rgba colour);
  void rect(float x0, float y0, float x1, float y1, Rgba colour);
  // A line `width` pixels wide, square-ended, as two triangles.
  void segment(ScreenPoint a, ScreenPoint b, float width, Rgba colour);
  void disc(ScreenPoint centre, float radius, int sides, Rgba colour);
  // Text whose top-left corner is (x, y), `scale` pixels per font pixel.
  void text(float x, float y, std::string_view utf8, int scale, Rgba colour);

  DrawList take();

 private:
  std::vector<Vertex>& current();
  DrawList list_;
  DepthMode mode_ = DepthMode::None;
};

}  // namespace btsynth::render
