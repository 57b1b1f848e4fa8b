// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/export/TreeExport.h"

#include <map>
#include <set>

namespace btsynth::interp::bt {

namespace {

std::string xmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string dotEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

// The argument of a OneTime/NotTriggered-style label "Name(arg)".
std::string inner(const std::string& label) {
  auto open = label.find('(');
  if (open == std::string::npos || label.back() != ')') return label;
  return label.substr(open + 1, label.size() - open - 2);
}

}  // namespace

std::string toBtCppXml(const std::string& treeId, const Tree& t, const std::vector<ActionInfo>& actions) {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<root BTCPP_format=\"4\" main_tree_to_execute=\"" + xmlEscape(treeId) + "\">\n";
  out += "  <BehaviorTree ID=\"" + xmlEscape(treeId) + "\">\n";
  std::map<std::string, std::vector<std::string>> actionModels;
  std::set<std::string> used;
  struct Item { NodeId n; int depth; bool close; };
  std::vector<Item> work;
  if (t.size()) work.push_back({t.root(), 2, false});
  while (!work.empty()) {
    Item it = work.back();
    work.pop_back();
    const std::string indent(size_t(it.depth) * 2, ' ');
    const Node& node = t.node(it.n);
    if (it.close) {
      out += indent + "</" + nodeKindName(node.kind) + ">\n";
      continue;
    }
    switch (node.kind) {
      case NodeKind::Condition:
        out += indent + "<Holds atom=\"" + xmlEscape(t.label(it.n)) + "\"/>\n";
        used.insert("Holds");
        break;
      case NodeKind::Action: {
        const ActionInfo& a = actions[node.payload];
        out += indent + "<" + xmlEscape(a.id);
        std::vector<std::string> names;
        for (const auto& [k, v] : a.ports) {
          out += " " + xmlEscape(k) + "=\"" + xmlEscape(v) + "\"";
          names.push_back(k);
        }
        out += "/>\n";
        actionModels[a.id] = names;
        break;
      }
      case NodeKind::OneTime:
        out += indent + "<OneTime flag=\"" + xmlEscape(t.label(it.n)) + "\"/>\n";
        used.insert("OneTime");
        break;
      case NodeKind::DisableOneTime:
        out += indent + "<DisableOneTime flag=\"" + xmlEscape(inner(t.label(it.n))) + "\"/>\n";
        used.insert("DisableOneTime");
        break;
      case NodeKind::NotTriggered:
        out += indent + "<NotTriggered trigger=\"" + xmlEscape(inner(t.label(it.n))) + "\"/>\n";
        used.insert("NotTriggered");
        break;
      case NodeKind::Acknowledge:
        out += indent + "<Acknowledge trigger=\"" + xmlEscape(inner(t.label(it.n))) + "\"/>\n";
        used.insert("Acknowledge");
        break;
      default:
        out += indent + "<" + nodeKindName(node.kind) + ">\n";
        work.push_back({it.n, it.depth, true});
        for (uint32_t i = node.count; i-- > 0;) work.push_back({t.child(it.n, i), it.depth + 1, false});
    }
  }
  out += "  </BehaviorTree>\n";
  out += "  <TreeNodesModel>\n";
  for (const auto& [id, ports] : actionModels) {
    out += "    <Action ID=\"" + xmlEscape(id) + "\">\n";
    for (const auto& p : ports) out += "      <input_port name=\"" + xmlEscape(p) + "\"/>\n";
    out += "    </Action>\n";
  }
  auto model = [&](const char* kind, const char* id, const char* port, const char* doc) {
    if (!used.count(id)) return;
    out += std::string("    <") + kind + " ID=\"" + id + "\">\n      <input_port name=\"" + port +
           "\">" + doc + "</input_port>\n    </" + kind + ">\n";
  };
  model("Action", "Acknowledge", "trigger", "clears the pending trigger of a reaction G (q -&gt; F s)");
  model("Action", "DisableOneTime", "flag", "sets the OneTime flag of an F sub-tree");
  model("Condition", "Holds", "atom", "a state formula over facts, places, events and inputs");
  model("Condition", "NotTriggered", "trigger", "no trigger of the reaction is pending");
  model("Condition", "OneTime", "flag", "the F sub-tree has already run once");
  out += "  </TreeNodesModel>\n</root>\n";
  return out;
}

std::string toDot(const std::string& treeId, const Tree& t) {
  std::string out = "digraph \"" + dotEscape(treeId) + "\" {\n  ordering=out;\n  node [fontname=\"Helvetica\"];\n";
  std::vector<NodeId> work;
  if (t.size()) work.push_back(t.root());
  std::string edges;
  while (!work.empty()) {
    NodeId n = work.back();
    work.pop_back();
    const Node& node = t.node(n);
    std::string shape, label;
    switch (node.kind) {
      case NodeKind::Sequence: shape = "box"; label = "→"; break;
      case NodeKind::ReactiveSequence: shape = "box"; label = "→ (reactive)"; break;
      case NodeKind::SequenceWithMemory: shape = "box"; label = "→* (memory)"; break;
      case NodeKind::Fallback: shape = "octagon"; label = "?"; break;
      case NodeKind::ReactiveFallback: shape = "octagon"; label = "? (reactive)"; break;
      case NodeKind::Condition:
      case NodeKind::OneTime:
      case NodeKind::NotTriggered: shape = "ellipse"; label = t.label(n); break;
      default: shape = "box\", style=\"rounded,filled\", fillcolor=\"#e8f0ff"; label = t.label(n); break;
    }
    out += "  n" + std::to_string(n) + " [shape=\"" + shape + "\", label=\"" + dotEscape(label) + "\"];\n";
    for (uint32_t i = 0; i < node.count; ++i)
      edges += "  n" + std::to_string(n) + " -> n" + std::to_string(t.child(n, i)) + ";\n";
    for (uint32_t i = node.count; i-- > 0;) work.push_back(t.child(n, i));
  }
  return out + edges + "}\n";
}

}  // namespace btsynth::interp::bt
