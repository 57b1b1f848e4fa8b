// SPDX-License-Identifier: GPL-3.0-or-later
// NotTriggered / Acknowledge: the latch of a reaction G (q -> F s). The
// executor sets it whenever q holds; the guarded sub-tree runs until s holds
// and then Acknowledge clears it, so a trigger that is gone by the time the
// robot looks is still answered.
#include "interpreter/bt/Engine.h"

namespace btsynth::interp::bt {

Status Engine::tickNotTriggered(NodeId n) {
  return pending_[tree_.node(n).payload] ? Status::Failure : Status::Success;
}

Status Engine::tickAcknowledge(NodeId n) {
  pending_[tree_.node(n).payload] = 0;
  return Status::Success;
}

}  // namespace btsynth::interp::bt
