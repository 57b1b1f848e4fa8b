// SPDX-License-Identifier: GPL-3.0-or-later
// Mesa's off-screen library, dlopen()ed so that a build runs where Mesa no
// longer ships it (OSMesa was removed in Mesa 25.1); the EGL back end covers
// those systems.
#pragma once

#include <string>

#include "render/Backend.h"

namespace btsynth::render {

inline constexpr const char* kOsmesaLibrary = "libOSMesa.so.8";

// Loads `library` and creates an RGBA context with a 24-bit depth buffer.
BackendOpenResult openOsmesaBackend(const std::string& library);

}  // namespace btsynth::render
