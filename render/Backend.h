// SPDX-License-Identifier: GPL-3.0-or-later
// A GL context that renders off screen, loaded at run time. The renderer keeps
// opened back ends for the life of the process, so a back end is opened once
// and then bound for each frame.
#pragma once

#include <memory>
#include <string>

#include "render/GlApi.h"

namespace btsynth::render {

class GlBackend {
 public:
  virtual ~GlBackend() = default;

  virtual const char* name() const = 0;  // "osmesa", "egl"
  // Makes the context current on the calling thread with a width x height
  // RGBA8 colour target and a depth buffer; "" or why not.
  virtual std::string bind(int width, int height) = 0;
  // Leaves no context current, so another thread or back end can take over.
  virtual void unbind() = 0;
  virtual const GlApi& gl() const = 0;
  virtual const std::string& renderer() const = 0;  // GL_RENDERER, e.g. "llvmpipe (...)"
};

struct BackendOpenResult {
  std::unique_ptr<GlBackend> backend;
  std::string error;  // "cannot load libOSMesa.so.8: ..." when backend is null
};

// A back end B (with `std::string open(library)`: "" or why not) opened,
// or the reason.
template <class B>
BackendOpenResult openBackend(const std::string& library) {
  auto backend = std::make_unique<B>();
  BackendOpenResult result;
  result.error = backend->open(library);
  if (result.error.empty()) result.backend = std::move(backend);
  return result;
}

}  // namespace btsynth::render
