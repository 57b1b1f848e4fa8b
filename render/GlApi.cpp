// SPDX-License-Identifier: GPL-3.0-or-later
#include "render/GlApi.h"

namespace btsynth::render {
namespace {

template <typename Fn>
bool resolve(Fn*& slot, const char* name, GlProcLookup lookup, void* context,
             std::string& missing) {
  slot = reinterpret_cast<Fn*>(lookup(name, context));
  if (!slot && missing.empty()) missing = std::string("missing GL entry point ") + name;
  return slot != nullptr;
}

}  // namespace

std::string GlApi::load(GlProcLookup lookup, void* context) {
  std::string missing;
#define BTSYNTH_GL(fn) resolve(fn, "gl" #fn, lookup, context, missing)
  BTSYNTH_GL(Viewport);
  BTSYNTH_GL(MatrixMode);
  BTSYNTH_GL(LoadIdentity);
  BTSYNTH_GL(Ortho);
  BTSYNTH_GL(ClearColor);
  BTSYNTH_GL(ClearDepth);
  BTSYNTH_GL(Clear);
  BTSYNTH_GL(Enable);
  BTSYNTH_GL(Disable);
  BTSYNTH_GL(BlendFunc);
  BTSYNTH_GL(DepthFunc);
  BTSYNTH_GL(DepthMask);
  BTSYNTH_GL(ShadeModel);
  BTSYNTH_GL(EnableClientState);
  BTSYNTH_GL(DisableClientState);
  BTSYNTH_GL(VertexPointer);
  BTSYNTH_GL(ColorPointer);
  BTSYNTH_GL(DrawArrays);
  BTSYNTH_GL(PixelStorei);
  BTSYNTH_GL(ReadPixels);
  BTSYNTH_GL(Finish);
  BTSYNTH_GL(GetError);
  BTSYNTH_GL(GetString);
#undef BTSYNTH_GL
  return missing;
}

}  // namespace btsynth::render
