// SPDX-License-Identifier: GPL-3.0-or-later
// The trace's node states (--trace-nodes, docs/trace-format.md): a mission's
// tree as a `tree` line, its nodes numbered in preorder, and after each tick
// a `nodes` line with the nodes whose state changed.
#pragma once

#include <string>
#include <vector>

#include "interpreter/bt/Engine.h"
#include "interpreter/check/Trace.h"

namespace btsynth::interp {

class NodeTrace {
 public:
  // The `tree` line of `tree`; every node is idle from here on.
  check::TreeEvent begin(const std::string& mission, const bt::Tree& tree);
  // The nodes whose state changed at `engine`'s last tick (none: an empty set).
  check::NodesEvent changes(const bt::Engine& engine);

  // The `tree` line alone (a mission's tree when it is declared).
  static check::TreeEvent treeEvent(const std::string& mission, const bt::Tree& tree);

 private:
  std::string mission_;
  std::vector<bt::NodeId> order_;        // preorder
  std::vector<bt::NodeState> last_;      // by preorder number
};

}  // namespace btsynth::interp
