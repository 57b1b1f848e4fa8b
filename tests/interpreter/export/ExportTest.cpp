// SPDX-License-Identifier: GPL-3.0-or-later
// `export bt` and `export world` on the paper's scenarios, through a real
// Session: the XML is read back with expat and compared, node by node, with
// the tree `show bt` prints; the DOT with the same tree and, where Graphviz
// is installed, with Graphviz's own parser; the world JSON with the script.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "interpreter/export/DotRender.h"
#include "interpreter/session/Session.h"
#include "tests/interpreter/export/XmlDom.h"

#ifdef BTSYNTH_TEST_CGRAPH
#include <graphviz/cgraph.h>
#endif

namespace btsynth::test {
namespace {

namespace fs = std::filesystem;
using lang::RunStatus;

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// One line of `show bt`: depth below the root and what it says
// ("ReactiveFallback", "Condition at(R, p1)", "Action MoveTo(p1)").
struct TreeLine {
  int depth = 0;
  std::string text;
  friend bool operator==(const TreeLine&, const TreeLine&) = default;
};

std::ostream& operator<<(std::ostream& os, const TreeLine& l) {
  return os << std::string(size_t(l.depth) * 2, ' ') << l.text;
}

// The lines of `show bt NAME` after its "NAME: N nodes" header. The drawing
// prefix is four columns per level: "│   ", "    ", "├── ", "└── ".
std::vector<TreeLine> printedTree(const std::string& shown) {
  std::vector<TreeLine> out;
  std::istringstream in(shown);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    size_t i = 0;
    int depth = 0;
    for (;;) {
      if (line.compare(i, 4, "    ") == 0) i += 4;
      else if (line.compare(i, std::string("│   ").size(), "│   ") == 0) i += std::string("│   ").size();
      else if (line.compare(i, std::string("├── ").size(), "├── ") == 0) i += std::string("├── ").size();
      else if (line.compare(i, std::string("└── ").size(), "└── ") == 0) i += std::string("└── ").size();
      else break;
      ++depth;
    }
    out.push_back({depth, line.substr(i)});
  }
  return out;
}

const std::set<std::string> kBuiltInControls = {"Sequence", "ReactiveSequence", "SequenceWithMemory",
                                                "Fallback", "ReactiveFallback"};

// The same lines as `show bt` would print them, from the XML tree: what a
// BehaviorTree.CPP user loading the file gets, in BT.CPP's order.
void xmlTreeLines(const XmlElement& e, int depth, std::vector<TreeLine>& out) {
  auto attr = [&](const char* k) { return e.attribute(k).value_or("<no " + std::string(k) + ">"); };
  std::string text;
  if (kBuiltInControls.count(e.name)) text = e.name;
  else if (e.name == "Holds") text = "Condition " + attr("atom");
  else if (e.name == "OneTime") text = "OneTime " + attr("flag");
  else if (e.name == "DisableOneTime") text = "Action DisableOneTime(" + attr("flag") + ")";
  else if (e.name == "NotTriggered") text = "Condition NotTriggered(" + attr("trigger") + ")";
  else if (e.name == "Acknowledge") text = "Action Acknowledge(" + attr("trigger") + ")";
  else {
    // An action of the bank: its ports are its bound arguments, in order.
    text = "Action " + e.name + "(";
    for (size_t i = 0; i < e.attributes.size(); ++i) text += (i ? ", " : "") + e.attributes[i].second;
    text += ")";
  }
  out.push_back({depth, text});
  for (const XmlElement& c : e.children) xmlTreeLines(c, depth + 1, out);
}

// What a user does: a session with the script loaded.
class ExportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(EXPORT_TEST_TMP) /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    session_ = std::make_unique<interp::Session>(interp::SessionOptions{}, out_, err_);
    ASSERT_FALSE(session_->startupError());
  }

  // Runs `text`; returns what it printed on stdout.
  std::string run(const std::string& text, RunStatus expected = RunStatus::Ok) {
    out_.str("");
    err_.str("");
    RunStatus st = session_->runSource(lang::SourceBuffer("<test>", text));
    EXPECT_EQ(st, expected) << text << "\n" << err_.str();
    return out_.str();
  }

  void loadSample(const std::string& name) {
    run("load \"" + std::string(BTSYNTH_SOURCE_DIR) + "/samples/" + name + ".bts\"\n");
  }

  std::string exported(const std::string& statement, const std::string& file) {
    const fs::path p = dir_ / file;
    EXPECT_EQ(run(statement + " \"" + p.string() + "\"\n"), "wrote " + p.string() + "\n");
    return readFile(p);
  }

  // Checks the XML of mission `name` against its printed tree; returns the
  // root element for further checks.
  XmlElement checkXml(const std::string& name, size_t nodes) {
    const std::string shown = run("show bt " + name + "\n");
    EXPECT_TRUE(shown.starts_with(name + ": " + std::to_string(nodes) + " nodes\n")) << shown;
    const std::vector<TreeLine> printed = printedTree(shown);
    EXPECT_EQ(printed.size(), nodes);

    const std::string xml = exported("export bt " + name, name + ".xml");
    XmlParseResult parsed = parseXml(xml);
    EXPECT_EQ(parsed.error, "");
    if (!parsed.root) return {};
    const XmlElement& root = *parsed.root;
    EXPECT_EQ(root.name, "root");
    EXPECT_EQ(root.attribute("BTCPP_format"), "4");
    EXPECT_EQ(root.attribute("main_tree_to_execute"), name);
    EXPECT_EQ(root.children.size(), 2u);
    auto trees = root.childrenNamed("BehaviorTree");
    EXPECT_EQ(trees.size(), 1u);
    auto models = root.childrenNamed("TreeNodesModel");
    EXPECT_EQ(models.size(), 1u);
    if (trees.size() != 1 || models.size() != 1) return root;
    EXPECT_EQ(trees[0]->attribute("ID"), name);
    EXPECT_EQ(trees[0]->children.size(), 1u);  // one root node

    std::vector<TreeLine> fromXml;
    for (const XmlElement& top : trees[0]->children) xmlTreeLines(top, 0, fromXml);
    EXPECT_EQ(fromXml, printed);

    // Every node that is not one of BT.CPP's own has exactly one model, of
    // the right kind, whose input ports are exactly the attributes it uses.
    std::map<std::string, std::pair<std::string, std::set<std::string>>> used;  // ID -> kind, ports
    std::vector<const XmlElement*> work = {trees[0]};
    while (!work.empty()) {
      const XmlElement* e = work.back();
      work.pop_back();
      for (const XmlElement& c : e->children) work.push_back(&c);
      if (e->name == "BehaviorTree" || kBuiltInControls.count(e->name)) {
        EXPECT_TRUE(e->attributes.empty() || e->name == "BehaviorTree") << e->name;
        continue;
      }
      EXPECT_TRUE(e->children.empty()) << e->name << " is a leaf";
      const bool condition = e->name == "Holds" || e->name == "OneTime" || e->name == "NotTriggered";
      auto& [kind, ports] = used[e->name];
      kind = condition ? "Condition" : "Action";
      for (const auto& [k, v] : e->attributes) ports.insert(k);
    }
    std::map<std::string, std::pair<std::string, std::set<std::string>>> modelled;
    for (const XmlElement& m : models[0]->children) {
      const std::string id = m.attribute("ID").value_or("");
      EXPECT_FALSE(modelled.count(id)) << "two models for " << id;
      auto& [kind, ports] = modelled[id];
      kind = m.name;
      for (const XmlElement* p : m.childrenNamed("input_port")) ports.insert(p->attribute("name").value_or(""));
      EXPECT_EQ(m.childrenNamed("input_port").size(), m.children.size()) << id;
    }
    EXPECT_EQ(modelled, used);
    return root;
  }

  // Checks the DOT of mission `name` against its printed tree: one node
  // statement per tree node in pre-order, edges parent -> child in child
  // order, the usual shapes.
  void checkDot(const std::string& name, size_t nodes) {
    const std::vector<TreeLine> printed = printedTree(run("show bt " + name + "\n"));
    const std::string dot = exported("export bt " + name, name + ".dot");
    ASSERT_TRUE(dot.starts_with("digraph \"" + name + "\" {\n  ordering=out;\n")) << dot;
    ASSERT_TRUE(dot.ends_with("}\n"));

    std::vector<std::string> ids;            // node statements, in order
    std::map<std::string, std::string> shapeOf, labelOf;  // by node id
    std::map<std::string, std::vector<std::string>> childrenOf;
    std::istringstream in(dot);
    for (std::string line; std::getline(in, line);) {
      if (line.find(" -> ") != std::string::npos) {
        const size_t arrow = line.find(" -> ");
        childrenOf[line.substr(2, arrow - 2)].push_back(line.substr(arrow + 4, line.size() - arrow - 5));
      } else if (line.starts_with("  n") && line.find(" [shape=\"") != std::string::npos) {
        const std::string id = line.substr(2, line.find(' ', 2) - 2);
        ids.push_back(id);
        // The attributes before the label: shape="..." and, for actions, a style.
        const size_t s = line.find("shape=\"");
        shapeOf[id] = line.substr(s, line.find(", label=\"") - s);
        const size_t l = line.find("label=\"") + 7;
        labelOf[id] = line.substr(l, line.rfind("\"]") - l);
      }
    }
    ASSERT_EQ(ids.size(), nodes);
    size_t edges = 0;
    for (const auto& [p, cs] : childrenOf) edges += cs.size();
    EXPECT_EQ(edges, nodes - 1);

    // Walk the DOT tree from the first node, children in edge order.
    std::vector<TreeLine> walked;
    std::vector<std::pair<std::string, int>> work = {{ids.front(), 0}};
    while (!work.empty()) {
      auto [id, depth] = work.back();
      work.pop_back();
      walked.push_back({depth, id});
      const auto& cs = childrenOf[id];
      for (auto it = cs.rbegin(); it != cs.rend(); ++it) work.push_back({*it, depth + 1});
    }
    ASSERT_EQ(walked.size(), printed.size());
    for (size_t i = 0; i < walked.size(); ++i) {
      SCOPED_TRACE(printed[i].text);
      EXPECT_EQ(walked[i].depth, printed[i].depth);
      EXPECT_EQ(walked[i].text, ids[i]) << "node statements are in pre-order";
      const std::string& t = printed[i].text;
      const std::string& shape = shapeOf[walked[i].text];
      const std::string& label = labelOf[walked[i].text];
      const std::map<std::string, std::pair<std::string, std::string>> controls = {
          {"Sequence", {"box", "→"}},
          {"ReactiveSequence", {"box", "→ (reactive)"}},
          {"SequenceWithMemory", {"box", "→* (memory)"}},
          {"Fallback", {"octagon", "?"}},
          {"ReactiveFallback", {"octagon", "? (reactive)"}}};
      if (auto c = controls.find(t); c != controls.end()) {
        EXPECT_EQ(shape, "shape=\"" + c->second.first + "\"");
        EXPECT_EQ(label, c->second.second);
      } else if (t.starts_with("Condition ") || t.starts_with("OneTime ")) {
        EXPECT_EQ(shape, "shape=\"ellipse\"");
        EXPECT_EQ(label, t.substr(t.find(' ') + 1));
      } else {
        ASSERT_TRUE(t.starts_with("Action ")) << t;
        EXPECT_EQ(shape, "shape=\"box\", style=\"rounded,filled\", fillcolor=\"#e8f0ff\"");
        EXPECT_EQ(label, t.substr(7));
      }
    }
  }

  // Graphviz's own reading of the DOT: its library and `dot -Tsvg`, each
  // where the build found it.
  void checkWithGraphviz(const std::string& name, size_t nodes) {
    const std::string dot = readFile(dir_ / (name + ".dot"));
    ASSERT_FALSE(dot.empty());
#ifdef BTSYNTH_TEST_CGRAPH
    Agraph_t* g = agmemread(dot.c_str());
    ASSERT_NE(g, nullptr) << "libcgraph cannot read the DOT";
    EXPECT_EQ(size_t(agnnodes(g)), nodes);
    EXPECT_EQ(size_t(agnedges(g)), nodes - 1);
    EXPECT_TRUE(agisdirected(g));
    EXPECT_STREQ(agget(g, const_cast<char*>("ordering")), "out");
    agclose(g);
#endif
#ifdef DOT_EXECUTABLE
    const fs::path in = dir_ / "check.dot";
    std::ofstream(in) << dot;
    const std::string cmd = std::string(DOT_EXECUTABLE) + " -Tsvg '" + in.string() + "' -o '" +
                            (dir_ / "check.svg").string() + "' 2>'" + (dir_ / "dot.err").string() + "'";
    const int status = std::system(cmd.c_str());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << readFile(dir_ / "dot.err");
    EXPECT_EQ(readFile(dir_ / "dot.err"), "");
    EXPECT_NE(readFile(dir_ / "check.svg").find("<svg"), std::string::npos);
#endif
  }

  fs::path dir_;
  std::ostringstream out_, err_;
  std::unique_ptr<interp::Session> session_;
};

// ---- Scenario 1: phi1 (delivery, OneTime) and phi2 (patrol) -----------------

TEST_F(ExportTest, Scenario1Phi1XmlMatchesTheTree) {
  loadSample("paper_scenario1");
  XmlElement root = checkXml("phi1", 21);
  // Beyond the structure: the exact ports of the delivery's actions, the
  // reactive nodes where the tree re-checks conditions, and the models.
  const std::string xml = readFile(dir_ / "phi1.xml");
  EXPECT_NE(xml.find("<Pick o=\"O\" p=\"(1,1)\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<Place o=\"O\" t=\"T\"/>"), std::string::npos);
  EXPECT_NE(xml.find("<MoveTo p=\"T\"/>"), std::string::npos);
  EXPECT_NE(xml.find("<OneTime flag=\"OneTime1\"/>"), std::string::npos);
  EXPECT_NE(xml.find("<DisableOneTime flag=\"OneTime1\"/>"), std::string::npos);
  EXPECT_NE(xml.find("<Holds atom=\"at(O, T)\"/>"), std::string::npos);
  size_t reactive = 0;
  for (size_t at = 0; (at = xml.find("<Reactive", at)) != std::string::npos; ++at) ++reactive;
  EXPECT_EQ(reactive, 6u);
  std::vector<std::string> ids;
  for (const XmlElement& m : root.childrenNamed("TreeNodesModel").at(0)->children)
    ids.push_back(m.name + " " + m.attribute("ID").value_or(""));
  EXPECT_EQ(ids, (std::vector<std::string>{"Action MoveTo", "Action Pick", "Action Place",
                                           "Action DisableOneTime", "Condition Holds",
                                           "Condition OneTime"}));
}

TEST_F(ExportTest, Scenario1Phi2XmlMatchesTheTree) {
  loadSample("paper_scenario1");
  checkXml("phi2", 22);
  const std::string xml = readFile(dir_ / "phi2.xml");
  for (const char* p : {"p1", "p2", "p3"}) {
    EXPECT_NE(xml.find("<MoveTo p=\"" + std::string(p) + "\"/>"), std::string::npos) << p;
    EXPECT_NE(xml.find("<TakeImage p=\"" + std::string(p) + "\"/>"), std::string::npos) << p;
  }
  EXPECT_EQ(xml.find("OneTime"), std::string::npos) << "a patrol has no F sub-tree";
}

TEST_F(ExportTest, Scenario1DotMatchesTheTree) {
  loadSample("paper_scenario1");
  checkDot("phi1", 21);
  checkDot("phi2", 22);
}

TEST_F(ExportTest, Scenario1World) {
  loadSample("paper_scenario1");
  auto j = nlohmann::json::parse(exported("export world", "w.json"));
  EXPECT_EQ(j["rows"], 7);
  EXPECT_EQ(j["cols"], 9);
  EXPECT_EQ(j["cell"], 1.0);
  EXPECT_EQ(j["moves"], 4);
  const nlohmann::json blocked = {{2, 2}, {2, 3}, {2, 4}, {3, 2}, {3, 4}, {4, 2},
                                  {4, 4}, {5, 4}, {5, 5}, {5, 6}, {7, 5}};
  EXPECT_EQ(j["blocked"], blocked);
  EXPECT_EQ(j["regions"], nlohmann::json::parse(R"({"RZ1": [[5,2]], "RZ2": [[4,9]], "T": [[6,9]],
                                                    "p1": [[4,3]], "p2": [[1,3]], "p3": [[3,8]]})"));
  EXPECT_EQ(j["slippery"], nlohmann::json::array());
  ASSERT_EQ(j["obstacles"].size(), 11u);
  EXPECT_EQ(j["obstacles"][0], nlohmann::json::parse(R"({"kind": "cell", "cell": [2,2]})"));
  EXPECT_EQ(j["obstacles"][10], nlohmann::json::parse(R"({"kind": "cell", "cell": [7,5]})"));
}

// ---- Scenario 2: phi3 (F then GF) -------------------------------------------

TEST_F(ExportTest, Scenario2XmlAndDotMatchTheTree) {
  loadSample("paper_scenario2");
  const std::string header = run("show bt phi3\n");
  const size_t nodes = std::stoul(header.substr(header.find(": ") + 2));
  checkXml("phi3", nodes);
  checkDot("phi3", nodes);
  const std::string xml = readFile(dir_ / "phi3.xml");
  EXPECT_NE(xml.find("<TakeImage p=\"p1\"/>"), std::string::npos);
  EXPECT_NE(xml.find("<TakeImage p=\"p2\"/>"), std::string::npos);
  EXPECT_NE(xml.find("<OneTime flag="), std::string::npos) << "F image(p1) runs once";
  auto j = nlohmann::json::parse(exported("export world", "w.json"));
  EXPECT_EQ(j["rows"], 10);
  EXPECT_EQ(j["cols"], 10);
  EXPECT_EQ(j["blocked"], nlohmann::json::array());
  EXPECT_EQ(j["obstacles"], nlohmann::json::array());
  EXPECT_EQ(j["regions"]["RZ2"], nlohmann::json::parse("[[7,3]]"));
}

// ---- Reactions, free geometry, slippery cells -------------------------------

TEST_F(ExportTest, ReactionNodesHaveModels) {
  loadSample("03_reaction");
  checkXml("patrol", 23);
  checkDot("patrol", 23);
  const std::string xml = readFile(dir_ / "patrol.xml");
  EXPECT_NE(xml.find("<NotTriggered trigger=\"alarm\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<Acknowledge trigger=\"alarm\"/>"), std::string::npos);
  EXPECT_NE(xml.find("<Condition ID=\"NotTriggered\">"), std::string::npos);
  EXPECT_NE(xml.find("<Action ID=\"Acknowledge\">"), std::string::npos);
}

// Issue 11: each alternative of a disjunction is its own Holds, named by
// its formula; it was `<Holds atom="alternative"/>` for every one, which a
// BT.CPP user could not tell apart (nor could our own conditions).
TEST_F(ExportTest, EachAlternativeHoldsItsOwnFormula) {
  run("world 3 by 3\nrobot R at (1,1)\n"
      "action A() pre - eff a\naction B() pre - eff b\naction C() pre - eff c\naction D() pre - eff d\n"
      "action E() pre - eff e\naction F1() pre - eff f\naction G1() pre - eff g\naction H() pre - eff h\n"
      "mission m: F ((a & b) | (c & d)) & F ((e & f) | (g & h))\n");
  checkXml("m", 31);
  checkDot("m", 31);
  const std::string xml = readFile(dir_ / "m.xml");
  for (const char* holds : {"a &amp; b | c &amp; d", "a &amp; b", "e &amp; f | g &amp; h", "e &amp; f"})
    EXPECT_NE(xml.find("<Holds atom=\"" + std::string(holds) + "\"/>"), std::string::npos) << holds << "\n" << xml;
  EXPECT_EQ(xml.find("alternative"), std::string::npos) << xml;
}

TEST_F(ExportTest, WorldHoldsFreeGeometryAndSlipperyCells) {
  run("world 4 by 5 cell 0.5\n"
      "obstacle (1,1)\n"
      "obstacle box at 1.5 1.0 size 0.6 0.2 yaw 30\n"
      "obstacle cylinder at 2.25 0.25 radius 0.1\n"
      "slippery (2,4)..(2,5)\n"
      "region goal = (4,5) (3,5)\n");
  auto j = nlohmann::json::parse(exported("export world", "w.json"));
  EXPECT_EQ(j["cell"], 0.5);
  EXPECT_EQ(j["slippery"], nlohmann::json::parse("[[2,4],[2,5]]"));
  EXPECT_EQ(j["regions"]["goal"], nlohmann::json::parse("[[3,5],[4,5]]"));
  EXPECT_EQ(j["obstacles"], nlohmann::json::parse(R"([
      {"kind": "cell", "cell": [1,1]},
      {"kind": "box", "x": 1.5, "y": 1.0, "width": 0.6, "height": 0.2, "yaw": 30.0},
      {"kind": "cylinder", "x": 2.25, "y": 0.25, "radius": 0.1}])"));
}

TEST_F(ExportTest, GraphvizReadsTheDot) {
#if !defined(BTSYNTH_TEST_CGRAPH) && !defined(DOT_EXECUTABLE)
  GTEST_SKIP() << "neither Graphviz's library nor its dot was found when the build was configured";
#endif
  loadSample("paper_scenario1");
  for (const char* m : {"phi1", "phi2"}) exported("export bt " + std::string(m), std::string(m) + ".dot");
  checkWithGraphviz("phi1", 21);
  checkWithGraphviz("phi2", 22);
}

// ---- Drawn directly, where the build has Graphviz ---------------------------

TEST_F(ExportTest, SvgAndPngAreDrawnWithGraphvizOrRefused) {
  loadSample("paper_scenario1");
  if (!interp::bt::dotRenderingBuiltIn()) {
    run("export bt phi1 \"" + (dir_ / "phi1.svg").string() + "\"\n", RunStatus::Error);
    EXPECT_NE(err_.str().find("error: this btsynth was built without Graphviz, so it cannot draw .svg; "
                              "export .dot and run `dot -Tsvg`"),
              std::string::npos)
        << err_.str();
    EXPECT_FALSE(fs::exists(dir_ / "phi1.svg"));
    return;
  }
  const std::string svg = exported("export bt phi1", "phi1.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("MoveTo((1,1))"), std::string::npos) << "the leaves are labelled";
  EXPECT_NE(svg.find("Pick(O, (1,1))"), std::string::npos);
  const std::string png = exported("export bt phi2", "phi2.png");
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
}

// Graphviz is dlopen()ed on the first drawing (export/DotRender.h). Where its
// library is missing at run time, or is not Graphviz, drawing is an error that
// names the library and the way out, nothing is written, and once the names
// are right again it draws. The overrides point dlopen at other libraries.
TEST_F(ExportTest, SvgWithoutGraphvizLibrariesIsAClearError) {
  if (!interp::bt::dotRenderingBuiltIn()) GTEST_SKIP() << "this build has no Graphviz to load";
  loadSample("paper_scenario1");
  struct Case {
    const char* cgraph;
    const char* gvc;
    std::string why;
  };
  const std::vector<Case> cases = {
      {"libbtsynth-missing-cgraph.so.6", "",
       "cannot load libbtsynth-missing-cgraph.so.6 (cannot open shared object file: No such file or directory)"},
      {"", "libbtsynth-missing-gvc.so.6",
       "cannot load libbtsynth-missing-gvc.so.6 (cannot open shared object file: No such file or directory)"},
      // zlib is always there (libpng needs it) and is not Graphviz.
      {"libz.so.1", "", "libz.so.1 lacks libcgraph's entry points"},
      {"", "libz.so.1", "libz.so.1 lacks libgvc's entry points"}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.why);
    setenv("BTSYNTH_CGRAPH_LIBRARY", c.cgraph, 1);
    setenv("BTSYNTH_GVC_LIBRARY", c.gvc, 1);
    // Twice: the failure is remembered, and says the same.
    for (int i = 0; i < 2; ++i) {
      run("export bt phi1 \"" + (dir_ / "phi1.svg").string() + "\"\n", RunStatus::Error);
      EXPECT_NE(err_.str().find("error: cannot draw .svg without Graphviz's library: " + c.why +
                                "; install it (Debian: libgvc6) or export .dot and run `dot -Tsvg`"),
                std::string::npos)
          << err_.str();
    }
    EXPECT_FALSE(fs::exists(dir_ / "phi1.svg"));
  }
  unsetenv("BTSYNTH_CGRAPH_LIBRARY");
  unsetenv("BTSYNTH_GVC_LIBRARY");
  EXPECT_NE(exported("export bt phi1", "phi1.svg").find("<svg"), std::string::npos);
}

TEST_F(ExportTest, BadExportsAreErrors) {
  loadSample("paper_scenario1");
  run("export bt phi1 \"" + (dir_ / "phi1.json").string() + "\"\n", RunStatus::Error);
  EXPECT_NE(err_.str().find("error: export bt writes .xml (BehaviorTree.CPP v4), .dot (Graphviz), .svg or "
                            ".png, not '.json'"),
            std::string::npos)
      << err_.str();
  run("export bt nope \"" + (dir_ / "x.xml").string() + "\"\n", RunStatus::Error);
  EXPECT_NE(err_.str().find("error: no mission named 'nope'"), std::string::npos) << err_.str();
  run("export world \"" + (dir_ / "w.xml").string() + "\"\n", RunStatus::Error);
  EXPECT_NE(err_.str().find("error: export world writes .json"), std::string::npos) << err_.str();
  // A missing folder is made; a path through a file cannot be.
  run("export bt phi1 \"" + (dir_ / "missing" / "phi1.xml").string() + "\"\n", RunStatus::Ok);
  EXPECT_TRUE(fs::exists(dir_ / "missing" / "phi1.xml"));
  run("export bt phi1 \"/dev/null/phi1.xml\"\n", RunStatus::Error);
  EXPECT_NE(err_.str().find("cannot write '/dev/null/phi1.xml': Not a directory"), std::string::npos) << err_.str();
}

}  // namespace
}  // namespace btsynth::test
