// SPDX-License-Identifier: GPL-3.0-or-later
// The message for a dlopen() that failed, read from dlerror():
//   cannot load libOSMesa.so.8 (cannot open shared object file: No such file or directory)
#pragma once

#include <dlfcn.h>

#include <string>

namespace btsynth::render {

inline std::string loadError(const std::string& library) {
  const char* raw = dlerror();
  std::string why = raw ? raw : "unknown error";
  // glibc prefixes the library name, which the message already has.
  if (why.rfind(library + ": ", 0) == 0) why.erase(0, library.size() + 2);
  return "cannot load " + library + " (" + why + ")";
}

}  // namespace btsynth::render
