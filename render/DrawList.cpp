// SPDX-License-Identifier: GPL-3.0-or-later
#include "render/DrawList.h"

#include <cmath>
#include <numbers>
#include <utility>

#include "render/Font.h"

namespace btsynth::render {

std::size_t DrawList::triangleCount() const {
  std::size_t n = 0;
  for (const DrawPass& pass : passes) n += pass.triangles.size() / 3;
  return n;
}

DrawListBuilder::DrawListBuilder(int width, int height, Rgba background) {
  list_.width = width;
  list_.height = height;
  list_.background = background;
}

void DrawListBuilder::setDepth(DepthMode mode) { mode_ = mode; }

std::vector<Vertex>& DrawListBuilder::current() {
  if (list_.passes.empty() || list_.passes.back().depth != mode_)
    list_.passes.push_back(DrawPass{mode_, {}});
  return list_.passes.back().triangles;
}

void DrawListBuilder::triangle(ScreenPoint a, ScreenPoint b, ScreenPoint c, Rgba k) {
  if (k.a == 0) return;
  std::vector<Vertex>& out = current();
  for (const ScreenPoint& p : {a, b, c}) out.push_back(Vertex{p.x, p.y, p.z, k.r, k.g, k.b, k.a});
}

void DrawListBuilder::convexPolygon(const std::vector<ScreenPoint>& points, Rgba colour) {
  for (std::size_t i = 1; i + 1 < points.size(); ++i)
    triangle(points[0], points[i], points[i + 1], colour);
}

void DrawListBuilder::rect(float x0, float y0, float x1, float y1, Rgba colour) {
  ScreenPoint a{x0, y0, 0}, b{x1, y0, 0}, c{x1, y1, 0}, d{x0, y1, 0};
  triangle(a, b, c, colour);
  triangle(a, c, d, colour);
}

void DrawListBuilder::segment(ScreenPoint a, ScreenPoint b, float width, Rgba colour) {
  float dx = b.x - a.x, dy = b.y - a.y;
  float len = std::sqrt(dx * dx + dy * dy);
  if (len <= 0.0f) return;
  // Half-width offsets along and across the segment: square caps make
  // polyline joints close without extra geometry.
  float ux = dx / len * width * 0.5f, uy = dy / len * width * 0.5f;
  ScreenPoint p0{a.x - ux - uy, a.y - uy + ux, a.z};
  ScreenPoint p1{b.x + ux - uy, b.y + uy + ux, b.z};
  ScreenPoint p2{b.x + ux + uy, b.y + uy - ux, b.z};
  ScreenPoint p3{a.x - ux + uy, a.y - uy - ux, a.z};
  triangle(p0, p1, p2, colour);
  triangle(p0, p2, p3, colour);
}

void DrawListBuilder::disc(ScreenPoint centre, float radius, int sides, Rgba colour) {
  std::vector<ScreenPoint> ring;
  ring.reserve(static_cast<std::size_t>(sides));
  for (int i = 0; i < sides; ++i) {
    double t = 2.0 * std::numbers::pi * i / sides;
    ring.push_back({centre.x + radius * static_cast<float>(std::cos(t)),
                    centre.y + radius * static_cast<float>(std::sin(t)), centre.z});
  }
  convexPolygon(ring, colour);
}

void DrawListBuilder::text(float x, float y, std::string_view utf8, int scale, Rgba colour) {
  float s = static_cast<float>(scale);
  float penX = x;
  for (char32_t cp : decodeUtf8(utf8)) {
    const Glyph& glyph = glyphFor(cp);
    // One quad per vertical run of lit pixels keeps the triangle count low.
    for (int col = 0; col < kGlyphWidth; ++col) {
      int row = 0;
      while (row < kGlyphHeight) {
        if (!glyphPixel(glyph, col, row)) {
          ++row;
          continue;
        }
        int end = row;
        while (end < kGlyphHeight && glyphPixel(glyph, col, end)) ++end;
        rect(penX + col * s, y + row * s, penX + (col + 1) * s, y + end * s, colour);
        row = end;
      }
    }
    penX += kGlyphAdvance * s;
  }
}

DrawList DrawListBuilder::take() {
  return std::exchange(list_, DrawList{list_.width, list_.height, list_.background, {}});
}

}  // namespace btsynth::render
