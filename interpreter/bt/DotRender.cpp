// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/bt/DotRender.h"

#ifdef BTSYNTH_HAVE_GRAPHVIZ
#include <graphviz/cgraph.h>
#include <graphviz/gvc.h>
#endif

namespace btsynth::interp::bt {

#ifdef BTSYNTH_HAVE_GRAPHVIZ

namespace {

// Graphviz reports through a process-wide callback; it is collected here
// instead of going to stderr, so the user sees one btsynth message.
std::string* graphvizMessages = nullptr;

int collectMessage(char* text) {
  if (graphvizMessages) {
    std::string line = text;
    while (!line.empty() && (line.back() == '\n' || line.back() == ' ')) line.pop_back();
    if (!line.empty()) *graphvizMessages += (graphvizMessages->empty() ? "" : "; ") + line;
  }
  return 0;
}

}  // namespace

bool dotRenderingBuiltIn() { return true; }

DotRenderResult renderDot(const std::string& dot, const std::string& format) {
  DotRenderResult r;
  std::string messages;
  graphvizMessages = &messages;
  agusererrf previous = agseterrf(collectMessage);
  GVC_t* gvc = gvContext();
  Agraph_t* g = agmemread(dot.c_str());
  if (!g) {
    r.error = "Graphviz cannot read the tree's DOT";
  } else if (gvLayout(gvc, g, "dot") != 0) {
    r.error = "Graphviz cannot lay out the tree";
  } else {
    char* data = nullptr;
    unsigned int length = 0;
    if (gvRenderData(gvc, g, format.c_str(), &data, &length) != 0 || data == nullptr) {
      r.error = "Graphviz cannot draw " + format + " (is its plugin for " + format + " installed?)";
    } else {
      r.bytes.assign(data, length);
      r.ok = true;
    }
    if (data) gvFreeRenderData(data);
    gvFreeLayout(gvc, g);
  }
  if (g) agclose(g);
  gvFreeContext(gvc);
  agseterrf(previous);
  graphvizMessages = nullptr;
  if (!r.ok && !messages.empty()) r.error += ": " + messages;
  return r;
}

#else

bool dotRenderingBuiltIn() { return false; }

DotRenderResult renderDot(const std::string&, const std::string& format) {
  DotRenderResult r;
  r.error = "this btsynth was built without Graphviz, so it cannot draw ." + format +
            "; export .dot and run `dot -T" + format + "`";
  return r;
}

#endif

}  // namespace btsynth::interp::bt
