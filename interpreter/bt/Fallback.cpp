// SPDX-License-Identifier: GPL-3.0-or-later
// Fallback: try children in order from the running one; the first success
// succeeds and rewinds.
#include "interpreter/bt/Engine.h"

namespace btsynth::interp::bt {

Status Engine::tickFallback(NodeId n, bool fresh) {
  const Node& node = tree_.node(n);
  uint32_t& i = cursor_[n];
  if (fresh) i = 0;
  for (; i < node.count; ++i) {
    Status s = tickNode(tree_.child(n, i));
    if (s == Status::Running) return s;
    if (s == Status::Success) { i = 0; return s; }
  }
  i = 0;
  return Status::Failure;
}

}  // namespace btsynth::interp::bt
