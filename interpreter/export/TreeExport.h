// SPDX-License-Identifier: GPL-3.0-or-later
// `export bt`: the tree as BehaviorTree.CPP v4 XML (with a TreeNodesModel so
// Groot2 opens it) or as Graphviz DOT with the usual BT shapes.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "interpreter/bt/Tree.h"

namespace btsynth::interp::bt {

// What an Action leaf's payload stands for: its node ID (the schema name)
// and its ports (parameter name, bound value).
struct ActionInfo {
  std::string id;
  std::vector<std::pair<std::string, std::string>> ports;
};

std::string toBtCppXml(const std::string& treeId, const Tree& tree, const std::vector<ActionInfo>& actions);
std::string toDot(const std::string& treeId, const Tree& tree);

}  // namespace btsynth::interp::bt
