// SPDX-License-Identifier: GPL-3.0-or-later
#include "render/Renderer.h"

#include <cstdlib>
#include <map>
#include <memory>
#include <mutex>

#include "render/Backend.h"
#include "render/EglBackend.h"
#include "render/GlDraw.h"
#include "render/OsmesaBackend.h"
#include "render/Painter.h"
#include "render/Png.h"

namespace btsynth::render {
namespace {

enum class Kind { Osmesa, Egl };

const char* kindName(Kind k) { return k == Kind::Osmesa ? "osmesa" : "egl"; }

std::string libraryFor(Kind k) {
  const char* override =
      std::getenv(k == Kind::Osmesa ? "BTSYNTH_OSMESA_LIBRARY" : "BTSYNTH_EGL_LIBRARY");
  if (override && *override) return override;
  return k == Kind::Osmesa ? kOsmesaLibrary : kEglLibrary;
}

// Opened back ends and remembered failures, keyed by kind and library so that
// a changed override is honoured. Allocated once and never destroyed: the
// contexts must outlive every static destructor that might still render, and
// Mesa tears itself down at exit.
struct Registry {
  std::mutex mutex;
  Image frame;  // reused by every frame, see drawWithGl
  std::map<std::string, std::unique_ptr<GlBackend>> open;
  std::map<std::string, std::string> failed;
};

Registry& registry() {
  static Registry* r = new Registry;
  return *r;
}

// Deterministic pixels: llvmpipe everywhere unless the user says otherwise.
void pinSoftwareRasterizer() {
  static std::once_flag once;
  std::call_once(once, [] {
    setenv("GALLIUM_DRIVER", "llvmpipe", 0);
    setenv("LIBGL_ALWAYS_SOFTWARE", "1", 0);
  });
}

struct Acquired {
  GlBackend* backend = nullptr;
  bool reused = false;
  std::string error;
};

// Caller holds the registry lock.
Acquired acquire(Registry& reg, Kind kind) {
  std::string library = libraryFor(kind);
  std::string key = std::string(kindName(kind)) + ":" + library;
  if (auto it = reg.open.find(key); it != reg.open.end()) return {it->second.get(), true, ""};
  if (auto it = reg.failed.find(key); it != reg.failed.end()) return {nullptr, false, it->second};
  pinSoftwareRasterizer();
  BackendOpenResult opened =
      kind == Kind::Osmesa ? openOsmesaBackend(library) : openEglBackend(library);
  if (!opened.backend) {
    reg.failed[key] = opened.error;
    return {nullptr, false, opened.error};
  }
  GlBackend* b = opened.backend.get();
  reg.open[key] = std::move(opened.backend);
  return {b, false, ""};
}

std::vector<Kind> candidates(BackendChoice choice) {
  switch (choice) {
    case BackendChoice::Osmesa: return {Kind::Osmesa};
    case BackendChoice::Egl: return {Kind::Egl};
    case BackendChoice::Auto: break;
  }
  return {Kind::Osmesa, Kind::Egl};
}

}  // namespace

std::optional<BackendChoice> parseBackendChoice(std::string_view text) {
  if (text == "auto") return BackendChoice::Auto;
  if (text == "osmesa") return BackendChoice::Osmesa;
  if (text == "egl") return BackendChoice::Egl;
  return std::nullopt;
}

const char* backendChoiceName(BackendChoice choice) {
  switch (choice) {
    case BackendChoice::Osmesa: return "osmesa";
    case BackendChoice::Egl: return "egl";
    case BackendChoice::Auto: break;
  }
  return "auto";
}

namespace {

// Renders into the registry's frame. Caller holds the registry lock.
RenderResult renderLocked(Registry& reg, const Scene& scene, BackendChoice choice) {
  RenderResult out;
  PaintResult painted = paintScene(scene);
  if (!painted.ok) {
    out.error = painted.error;
    return out;
  }
  std::string reasons;
  for (Kind kind : candidates(choice)) {
    auto note = [&](const std::string& why) {
      reasons += (reasons.empty() ? "" : "; ") + std::string(kindName(kind)) + ": " + why;
    };
    Acquired got = acquire(reg, kind);
    if (!got.backend) {
      note(got.error);
      continue;
    }
    if (std::string e = got.backend->bind(scene.width, scene.height); !e.empty()) {
      got.backend->unbind();
      note(e);
      continue;
    }
    GlDrawResult drawn = drawWithGl(got.backend->gl(), painted.drawList, reg.frame);
    // Released after every frame: the next one may come from another thread
    // or want the other back end, and EGL refuses a context current elsewhere.
    got.backend->unbind();
    if (!drawn.ok) {
      note(drawn.error);
      continue;
    }
    out.ok = true;
    out.backendUsed = got.backend->name();
    out.renderer = got.backend->renderer();
    out.contextReused = got.reused;
    return out;
  }
  if (choice == BackendChoice::Auto)
    out.error = "cannot render: no rendering back end works (" + reasons + ")";
  else
    out.error = "cannot render with " + reasons;
  return out;
}

}  // namespace

ImageRenderResult renderToImage(const Scene& scene, BackendChoice choice) {
  Registry& reg = registry();
  std::lock_guard<std::mutex> lock(reg.mutex);
  ImageRenderResult out;
  out.status = renderLocked(reg, scene, choice);
  if (out.status.ok) out.image = reg.frame;
  return out;
}

RenderResult renderToPng(const RenderRequest& request) {
  Registry& reg = registry();
  std::lock_guard<std::mutex> lock(reg.mutex);
  RenderResult status = renderLocked(reg, request.scene, request.backend);
  if (!status.ok) return status;
  PngWriteResult written = writePng(request.path, reg.frame);
  if (!written.ok) {
    status.ok = false;
    status.error = written.error;
  }
  return status;
}

std::vector<BackendProbe> probeBackends() {
  Registry& reg = registry();
  std::lock_guard<std::mutex> lock(reg.mutex);
  std::vector<BackendProbe> probes;
  for (Kind kind : candidates(BackendChoice::Auto)) {
    Acquired got = acquire(reg, kind);
    probes.push_back({kindName(kind), got.backend != nullptr,
                      got.backend ? got.backend->renderer() : got.error});
  }
  return probes;
}

std::string availableBackends() {
  std::string names;
  for (const BackendProbe& p : probeBackends())
    if (p.available) names += (names.empty() ? "" : ", ") + p.name;
  return names.empty() ? "none" : names;
}

}  // namespace btsynth::render
