// SPDX-License-Identifier: GPL-3.0-or-later
// The spec's example scripts, and their copies in samples/, parse cleanly
// and say what they say.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "LangTestUtil.h"
#include "lang/Classifier.h"

namespace btsynth::lang {
namespace {

using namespace test;

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in) << "cannot open " << path;
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Example {
  const char* file;
  size_t statements;
  std::vector<std::string> missions;   // "name: conjunct kinds"
};

const Example kExamples[] = {
    {"paper_scenario1.bts", 24,
     {"phi1: safety safety reachability",
      "phi2: safety safety recurrence recurrence recurrence"}},
    {"paper_scenario2.bts", 13, {"phi3: safety safety reachability recurrence"}},
    {"unrealizable.bts", 7, {"reach: reachability"}},
};

void checkExample(const std::string& dir, const Example& e) {
  SCOPED_TRACE(dir + "/" + e.file);
  SourceBuffer source(e.file, readFile(dir + "/" + e.file));
  ParseResult r = parse(source);
  EXPECT_EQ(renderAll(source, r.diagnostics), "");
  EXPECT_FALSE(r.incomplete);
  EXPECT_EQ(r.statements.size(), e.statements);
  std::vector<std::string> missions;
  for (const Statement& s : r.statements) {
    const auto* m = std::get_if<MissionStmt>(&s.body);
    if (!m) continue;
    auto c = classifyMission(*m->formula);
    ASSERT_TRUE(std::holds_alternative<ClassifiedMission>(c)) << m->text;
    std::string line = m->name.text + ":";
    for (const Conjunct& k : std::get<ClassifiedMission>(c).conjuncts)
      line += std::string(" ") + conjunctKindName(k.kind);
    missions.push_back(line);
    EXPECT_EQ(toSpotString(*m->formula), m->text);   // the examples are already in Spot form
  }
  EXPECT_EQ(missions, e.missions);
}

// The spec folder sits beside the checkout (as in CI); a bare clone
// elsewhere has only the copies in samples/.
bool haveSpec() { return std::ifstream(std::string(BTSYNTH_SPEC_EXAMPLES_DIR) + "/paper_scenario1.bts").good(); }

TEST(Examples, SpecExamplesParseClean) {
  if (!haveSpec()) GTEST_SKIP() << "no " << BTSYNTH_SPEC_EXAMPLES_DIR << " beside this checkout";
  for (const Example& e : kExamples) checkExample(BTSYNTH_SPEC_EXAMPLES_DIR, e);
}

TEST(Examples, SampleCopiesParseClean) {
  for (const Example& e : kExamples) checkExample(BTSYNTH_SAMPLES_DIR, e);
}

TEST(Examples, Scenario1Details) {
  SourceBuffer source("s1", readFile(std::string(BTSYNTH_SAMPLES_DIR) + "/paper_scenario1.bts"));
  ParseResult r = parse(source);
  ASSERT_EQ(r.statements.size(), 24u);
  const auto& w = std::get<WorldStmt>(r.statements[0].body);
  EXPECT_EQ(w.rows, 7);
  EXPECT_EQ(w.cols, 9);
  const auto& o = std::get<ObstacleCellsStmt>(r.statements[1].body);
  EXPECT_EQ(o.cells.size(), 11u);
  EXPECT_EQ(std::get<RegionStmt>(r.statements[4].body).name.text, "T");
  const auto& pick = std::get<ActionStmt>(r.statements[12].body);
  EXPECT_EQ(pick.name.text, "Pick");
  EXPECT_EQ(pick.pre.size(), 3u);
  EXPECT_EQ(pick.eff.size(), 3u);
  EXPECT_EQ(pick.takes, 1.0);
  const auto& img = std::get<ActionStmt>(r.statements[14].body);
  EXPECT_EQ(img.emits.size(), 1u);
  EXPECT_EQ(std::get<RunStmt>(r.statements[21].body).bound, RunStmt::Bound::Cycles);
  EXPECT_EQ(std::get<ShowStmt>(r.statements[23].body).what, ShowStmt::What::World);
}

}  // namespace
}  // namespace btsynth::lang
