// SPDX-License-Identifier: GPL-3.0-or-later
// Sequence: tick children in order from the running one; the first failure
// fails the sequence and rewinds it.
#include "interpreter/bt/Engine.h"

namespace btsynth::interp::bt {

Status Engine::tickSequence(NodeId n, bool fresh) {
  const Node& node = tree_.node(n);
  uint32_t& i = cursor_[n];
  if (fresh) i = 0;
  for (; i < node.count; ++i) {
    Status s = tickNode(tree_.child(n, i));
    if (s == Status::Running) return s;
    if (s == Status::Failure) { i = 0; return s; }
  }
  i = 0;
  return Status::Success;
}

}  // namespace btsynth::interp::bt
