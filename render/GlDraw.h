// SPDX-License-Identifier: GPL-3.0-or-later
// Submits a DrawList through a GlApi into whatever colour target the back end
// has bound, then reads the pixels back top row first. Fixed-function state
// only, set in full on every call because contexts are reused between frames.
#pragma once

#include <string>

#include "render/DrawList.h"
#include "render/GlApi.h"
#include "render/Image.h"

namespace btsynth::render {

struct GlDrawResult {
  bool ok = false;
  std::string error;  // "GL error 0x0505 while drawing"
};

// Reads into `target`, reusing its storage when the size is unchanged: fresh
// multi-megabyte buffers cost more in page faults than the drawing itself.
GlDrawResult drawWithGl(const GlApi& gl, const DrawList& list, Image& target);

}  // namespace btsynth::render
