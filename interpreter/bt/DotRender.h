// SPDX-License-Identifier: GPL-3.0-or-later
// `export bt NAME "F.svg"|"F.png"`: the tree's DOT text laid out and drawn by
// Graphviz's own library, when btsynth was built with it (libgvc found by
// CMake at configure time); otherwise a clear error pointing at `.dot`.
#pragma once

#include <string>

namespace btsynth::interp::bt {

struct DotRenderResult {
  bool ok = false;
  std::string bytes;  // the SVG or PNG file
  std::string error;  // "Graphviz cannot lay out the tree: ..."
};

// Whether this build can draw DOT itself.
bool dotRenderingBuiltIn();

// `format` is "svg" or "png".
DotRenderResult renderDot(const std::string& dot, const std::string& format);

}  // namespace btsynth::interp::bt
