// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/bt/Engine.h"

namespace btsynth::interp::bt {

Status Engine::tickAction(NodeId n, bool fresh) {
  return host_.action(tree_.node(n).payload, fresh);
}

}  // namespace btsynth::interp::bt
