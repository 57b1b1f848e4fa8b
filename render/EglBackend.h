// SPDX-License-Identifier: GPL-3.0-or-later
// EGL on Mesa's surfaceless platform (EGL_MESA_platform_surfaceless): a
// desktop-GL compatibility context with no window system, drawing into a
// framebuffer object. libEGL is dlopen()ed, as OSMesa is.
#pragma once

#include <string>

#include "render/Backend.h"

namespace btsynth::render {

inline constexpr const char* kEglLibrary = "libEGL.so.1";

BackendOpenResult openEglBackend(const std::string& library);

}  // namespace btsynth::render
