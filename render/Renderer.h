// SPDX-License-Identifier: GPL-3.0-or-later
// The renderer's front door: a Scene in, a PNG (or an Image) out.
//
// Back ends are chosen at run time: OSMesa first, then EGL surfaceless, both
// dlopen()ed, so a binary without either still runs and only rendering fails,
// with a message. Contexts are created once per process and reused, so
// animation frames cost a paint and a read-back, not a context.
//
// Unless GALLIUM_DRIVER / LIBGL_ALWAYS_SOFTWARE are already set, the renderer
// sets them to llvmpipe / 1 before loading Mesa: snapshots are the same pixels
// on every machine. BTSYNTH_OSMESA_LIBRARY and BTSYNTH_EGL_LIBRARY override the
// library names (a custom Mesa build; the tests point them at nothing).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "render/Image.h"
#include "render/Scene.h"

namespace btsynth::render {

enum class BackendChoice { Auto, Osmesa, Egl };

std::optional<BackendChoice> parseBackendChoice(std::string_view text);  // auto|osmesa|egl
const char* backendChoiceName(BackendChoice choice);

struct RenderRequest {
  Scene scene;
  std::string path;  // the PNG to write
  BackendChoice backend = BackendChoice::Auto;
};

struct RenderResult {
  bool ok = false;
  std::string error;        // "cannot write 'x.png': Permission denied"
  std::string backendUsed;  // "osmesa" or "egl"
  std::string renderer;     // GL_RENDERER of that back end, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  bool contextReused = false;  // the back end was already open in this process
};

RenderResult renderToPng(const RenderRequest& request);

struct ImageRenderResult {
  RenderResult status;
  Image image;
};

// The same picture without the file: for golden tests and callers that encode
// frames themselves.
ImageRenderResult renderToImage(const Scene& scene, BackendChoice backend = BackendChoice::Auto);

struct BackendProbe {
  std::string name;  // "osmesa", "egl"
  bool available = false;
  std::string detail;  // the GL renderer, or why the back end cannot open
};

// Opens (and keeps) each back end to see whether it works, in Auto's order.
std::vector<BackendProbe> probeBackends();
// "osmesa, egl", "egl", or "none", for `help` and error messages.
std::string availableBackends();

}  // namespace btsynth::render
