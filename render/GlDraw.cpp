// SPDX-License-Identifier: GPL-3.0-or-later
#include "render/GlDraw.h"

#include <cstdio>
#include <algorithm>

namespace btsynth::render {
namespace {

std::string glErrorText(GLenum code, const char* stage) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "GL error 0x%04X while %s", static_cast<unsigned>(code), stage);
  return buf;
}

}  // namespace

GlDrawResult drawWithGl(const GlApi& gl, const DrawList& list, Image& target) {
  GlDrawResult result;
  while (gl.GetError() != GL_NO_ERROR) {
  }  // stale errors are not this frame's

  gl.Viewport(0, 0, list.width, list.height);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  // Pixels with y down; near = +1, far = -1 so a vertex's z is its NDC depth.
  gl.Ortho(0.0, list.width, list.height, 0.0, 1.0, -1.0);
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();

  // Deterministic pixels: no dithering, no smoothing, no multisampling, flat
  // colours; blending only for the translucent overlays.
  gl.Disable(GL_DITHER);
  gl.Disable(GL_LIGHTING);
  gl.Disable(GL_CULL_FACE);
  gl.Disable(GL_POLYGON_SMOOTH);
  gl.Disable(GL_MULTISAMPLE);
  gl.Disable(GL_SCISSOR_TEST);
  gl.Disable(GL_TEXTURE_2D);
  gl.ShadeModel(GL_FLAT);
  gl.Enable(GL_BLEND);
  gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);

  const Rgba& bg = list.background;
  gl.ClearColor(bg.r / 255.0f, bg.g / 255.0f, bg.b / 255.0f, 1.0f);
  gl.ClearDepth(1.0);
  gl.DepthMask(GL_TRUE);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.EnableClientState(GL_COLOR_ARRAY);
  for (const DrawPass& pass : list.passes) {
    switch (pass.depth) {
      case DepthMode::None:
        gl.Disable(GL_DEPTH_TEST);
        gl.DepthMask(GL_FALSE);
        break;
      case DepthMode::Ground:
        gl.Enable(GL_DEPTH_TEST);
        gl.DepthFunc(GL_ALWAYS);
        gl.DepthMask(GL_TRUE);
        break;
      case DepthMode::Solid:
        gl.Enable(GL_DEPTH_TEST);
        gl.DepthFunc(GL_LEQUAL);
        gl.DepthMask(GL_TRUE);
        break;
    }
    if (pass.triangles.empty()) continue;
    const Vertex* v = pass.triangles.data();
    gl.VertexPointer(3, GL_FLOAT, sizeof(Vertex), &v->x);
    gl.ColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), &v->r);
    gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(pass.triangles.size()));
  }
  gl.DisableClientState(GL_COLOR_ARRAY);
  gl.DisableClientState(GL_VERTEX_ARRAY);
  gl.DepthMask(GL_TRUE);
  if (GLenum e = gl.GetError(); e != GL_NO_ERROR) {
    result.error = glErrorText(e, "drawing");
    return result;
  }

  target.width = list.width;
  target.height = list.height;
  target.rgba.resize(static_cast<std::size_t>(list.width) * list.height * 4);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, list.width, list.height, GL_RGBA, GL_UNSIGNED_BYTE, target.rgba.data());
  gl.Finish();
  if (GLenum e = gl.GetError(); e != GL_NO_ERROR) {
    result.error = glErrorText(e, "reading pixels");
    return result;
  }
  // GL reads bottom row first; the image wants the top row first.
  std::size_t stride = static_cast<std::size_t>(list.width) * 4;
  std::uint8_t* data = target.rgba.data();
  for (int y = 0; y < list.height / 2; ++y)
    std::swap_ranges(data + y * stride, data + (y + 1) * stride,
                     data + (list.height - 1 - y) * stride);
  // Blending leaves coverage in the alpha channel; a snapshot is opaque.
  for (std::size_t i = 3; i < target.rgba.size(); i += 4) data[i] = 255;
  result.ok = true;
  return result;
}

}  // namespace btsynth::render
