// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/export/DotRender.h"

#ifdef BTSYNTH_HAVE_GRAPHVIZ
#include <dlfcn.h>
// Only for the prototypes and types: nothing of Graphviz is linked.
#include <graphviz/cgraph.h>
#include <graphviz/gvc.h>

#include <cstdlib>
#include <map>
#include <mutex>

#include "render/LoadError.h"
#endif

namespace btsynth::interp::bt {

#ifdef BTSYNTH_HAVE_GRAPHVIZ

namespace {

// Graphviz is dlopen()ed on the first .svg/.png export instead of linked:
// libgvc and libcgraph with what they pull in (libcdt, libpathplan, libxdot,
// libltdl, libexpat) were most of the dynamic loader's work at every start-up
// (docs/performance.md, start-up), for a command few sessions use. The real
// headers give the prototypes, so the pointers below cannot drift from them.
struct GraphvizApi {
  decltype(&::agseterrf) agseterrf = nullptr;
  decltype(&::agmemread) agmemread = nullptr;
  decltype(&::agclose) agclose = nullptr;
  decltype(&::gvContext) gvContext = nullptr;
  decltype(&::gvLayout) gvLayout = nullptr;
  decltype(&::gvRenderData) gvRenderData = nullptr;
  decltype(&::gvFreeRenderData) gvFreeRenderData = nullptr;
  decltype(&::gvFreeLayout) gvFreeLayout = nullptr;
  // One context for the process, made on the first drawing and never
  // freed. Graphviz 2.42's pango plugin (Debian 12) remembers the last
  // font name as a pointer into the context's font dictionary and compares
  // it with strcmp on the next drawing: freeing the context between two
  // drawings makes that a use after free (AddressSanitizer caught it in
  // ExportTest). Later Graphviz copies the name.
  GVC_t* context = nullptr;
};

// BTSYNTH_CGRAPH_LIBRARY / BTSYNTH_GVC_LIBRARY override the names, as
// render/ does for Mesa (the tests point them at nothing).
std::string libraryName(const char* variable, const char* standard) {
  const char* override = std::getenv(variable);
  return override && *override ? override : standard;
}

template <typename F>
bool lookup(void* handle, const char* name, F& fn) {
  fn = reinterpret_cast<F>(dlsym(handle, name));
  return fn != nullptr;
}

// Loads both libraries and resolves the entry points; "" or why not.
std::string openGraphviz(const std::string& cgraphLibrary, const std::string& gvcLibrary, GraphvizApi& api) {
  // RTLD_LOCAL: Graphviz's symbols must not satisfy lookups meant for other
  // code. libcgraph first and by the soname libgvc itself needs, so that the
  // error callback set below is the one libgvc reports through.
  void* cgraph = dlopen(cgraphLibrary.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!cgraph) return render::loadError(cgraphLibrary);
  if (!lookup(cgraph, "agseterrf", api.agseterrf) || !lookup(cgraph, "agmemread", api.agmemread) ||
      !lookup(cgraph, "agclose", api.agclose)) {
    dlclose(cgraph);
    return cgraphLibrary + " lacks libcgraph's entry points";
  }
  void* gvc = dlopen(gvcLibrary.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!gvc) {
    std::string why = render::loadError(gvcLibrary);
    dlclose(cgraph);
    return why;
  }
  if (!lookup(gvc, "gvContext", api.gvContext) || !lookup(gvc, "gvLayout", api.gvLayout) ||
      !lookup(gvc, "gvRenderData", api.gvRenderData) || !lookup(gvc, "gvFreeRenderData", api.gvFreeRenderData) ||
      !lookup(gvc, "gvFreeLayout", api.gvFreeLayout)) {
    dlclose(gvc);
    dlclose(cgraph);
    return gvcLibrary + " lacks libgvc's entry points";
  }
  // Once loaded, never dlclose()d: gvContext() loads Graphviz's plugins
  // (libgvplugin_*), which are linked against both and stay loaded.
  return "";
}

// Loaded libraries and remembered failures, keyed by the two names so that a
// changed override is honoured and a failure is not retried. Allocated once
// and never destroyed, like the libraries themselves.
struct Registry {
  std::mutex mutex;  // also serializes renderDot: Graphviz keeps global state
  std::map<std::string, GraphvizApi> open;
  std::map<std::string, std::string> failed;
};

Registry& registry() {
  static Registry* r = new Registry;
  return *r;
}

// Caller holds the registry lock. The API, or nullptr and `error`.
GraphvizApi* acquire(Registry& reg, std::string& error) {
  const std::string cgraph = libraryName("BTSYNTH_CGRAPH_LIBRARY", "libcgraph.so.6");
  const std::string gvc = libraryName("BTSYNTH_GVC_LIBRARY", "libgvc.so.6");
  const std::string key = cgraph + "\n" + gvc;
  if (auto it = reg.open.find(key); it != reg.open.end()) return &it->second;
  if (auto it = reg.failed.find(key); it == reg.failed.end()) {
    GraphvizApi api;
    if (std::string why = openGraphviz(cgraph, gvc, api); why.empty()) return &(reg.open[key] = api);
    else reg.failed[key] = why;
  }
  error = reg.failed[key];
  return nullptr;
}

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
  Registry& reg = registry();
  std::lock_guard<std::mutex> lock(reg.mutex);
  std::string loadError;
  GraphvizApi* gv = acquire(reg, loadError);
  if (!gv) {
    r.error = "cannot draw ." + format + " without Graphviz's library: " + loadError +
              "; install it (Debian: libgvc6) or export .dot and run `dot -T" + format + "`";
    return r;
  }
  std::string messages;
  graphvizMessages = &messages;
  agusererrf previous = gv->agseterrf(collectMessage);
  if (!gv->context) gv->context = gv->gvContext();
  GVC_t* gvc = gv->context;
  Agraph_t* g = gv->agmemread(dot.c_str());
  if (!g) {
    r.error = "Graphviz cannot read the tree's DOT";
  } else if (gv->gvLayout(gvc, g, "dot") != 0) {
    r.error = "Graphviz cannot lay out the tree";
  } else {
    char* data = nullptr;
    unsigned int length = 0;
    if (gv->gvRenderData(gvc, g, format.c_str(), &data, &length) != 0 || data == nullptr) {
      r.error = "Graphviz cannot draw " + format + " (is its plugin for " + format + " installed?)";
    } else {
      r.bytes.assign(data, length);
      r.ok = true;
    }
    if (data) gv->gvFreeRenderData(data);
    gv->gvFreeLayout(gvc, g);
  }
  if (g) gv->agclose(g);
  gv->agseterrf(previous);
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
