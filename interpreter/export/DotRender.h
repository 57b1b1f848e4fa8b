// SPDX-License-Identifier: GPL-3.0-or-later
// `export bt NAME "F.svg"|"F.png"`: the tree's DOT text laid out and drawn by
// Graphviz's own library, when btsynth was built with its headers (libgvc
// found by CMake at configure time); otherwise a clear error pointing at `.dot`.
// The library is not linked: libcgraph.so.6 and libgvc.so.6 are dlopen()ed on
// the first drawing, so start-up does not pay for them and a btsynth whose
// Graphviz is missing at run time still runs, and says so when asked to draw.
// BTSYNTH_CGRAPH_LIBRARY and BTSYNTH_GVC_LIBRARY override the library names
// (the tests point them at nothing).
#pragma once

#include <string>

namespace btsynth::interp::bt {

struct DotRenderResult {
  bool ok = false;
  std::string bytes;  // the SVG or PNG file
  std::string error;  // "Graphviz cannot lay out the tree: ...", "cannot draw .svg without Graphviz's library: ..."
};

// Whether this build has the drawing compiled in. It still needs Graphviz's
// library at run time; answering loads nothing.
bool dotRenderingBuiltIn();

// `format` is "svg" or "png".
DotRenderResult renderDot(const std::string& dot, const std::string& format);

}  // namespace btsynth::interp::bt
