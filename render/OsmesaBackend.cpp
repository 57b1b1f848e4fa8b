// SPDX-License-Identifier: GPL-3.0-or-later
#include "render/OsmesaBackend.h"

#include "render/LoadError.h"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstdint>
#include <vector>

namespace btsynth::render {
namespace {

class OsmesaBackend final : public GlBackend {
 public:
  ~OsmesaBackend() override {
    if (context_) destroyContext_(context_);
  }
  const char* name() const override { return "osmesa"; }
  std::string bind(int width, int height) override;
  void unbind() override { makeCurrent_(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0); }
  const GlApi& gl() const override { return gl_; }
  const std::string& renderer() const override { return renderer_; }

  std::string open(const std::string& library);

 private:
  static void* lookup(const char* name, void* self) {
    auto* b = static_cast<OsmesaBackend*>(self);
    return reinterpret_cast<void*>(b->getProcAddress_(name));
  }

  void* handle_ = nullptr;
  OSMesaContext context_ = nullptr;
  OSMesaContext (*createContextExt_)(GLenum, GLint, GLint, GLint, OSMesaContext) = nullptr;
  void (*destroyContext_)(OSMesaContext) = nullptr;
  GLboolean (*makeCurrent_)(OSMesaContext, void*, GLenum, GLsizei, GLsizei) = nullptr;
  OSMESAproc (*getProcAddress_)(const char*) = nullptr;
  std::vector<std::uint8_t> buffer_;  // OSMesa renders straight into this
  GlApi gl_;
  std::string renderer_;
};

std::string OsmesaBackend::open(const std::string& library) {
  // RTLD_LOCAL: Mesa's symbols must not satisfy lookups meant for other code.
  handle_ = dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle_) return loadError(library);
  // The library is deliberately never dlclose()d: Mesa does not survive being
  // unloaded while its threads and atexit handlers are registered.
  createContextExt_ =
      reinterpret_cast<decltype(createContextExt_)>(dlsym(handle_, "OSMesaCreateContextExt"));
  destroyContext_ =
      reinterpret_cast<decltype(destroyContext_)>(dlsym(handle_, "OSMesaDestroyContext"));
  makeCurrent_ = reinterpret_cast<decltype(makeCurrent_)>(dlsym(handle_, "OSMesaMakeCurrent"));
  getProcAddress_ =
      reinterpret_cast<decltype(getProcAddress_)>(dlsym(handle_, "OSMesaGetProcAddress"));
  if (!createContextExt_ || !destroyContext_ || !makeCurrent_ || !getProcAddress_)
    return library + " lacks the OSMesa entry points";
  context_ = createContextExt_(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!context_) return "OSMesaCreateContextExt failed";
  if (std::string e = bind(16, 16); !e.empty()) return e;
  if (std::string e = gl_.load(lookup, this); !e.empty()) {
    unbind();
    return e;
  }
  const GLubyte* r = gl_.GetString(GL_RENDERER);
  renderer_ = r ? reinterpret_cast<const char*>(r) : "unknown";
  unbind();
  return "";
}

std::string OsmesaBackend::bind(int width, int height) {
  buffer_.resize(static_cast<std::size_t>(width) * height * 4);
  if (!makeCurrent_(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height))
    return "OSMesaMakeCurrent failed for " + std::to_string(width) + "x" + std::to_string(height);
  return "";
}

}  // namespace

BackendOpenResult openOsmesaBackend(const std::string& library) { return openBackend<OsmesaBackend>(library); }

}  // namespace btsynth::render
