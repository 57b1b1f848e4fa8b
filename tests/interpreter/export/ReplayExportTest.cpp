// SPDX-License-Identifier: GPL-3.0-or-later
// The replay page's data (export/ReplayPage.h): what `export replay` and
// `btsynth --replay` insert into the template, read back out of the HTML
// and compared with the session's trace and winning set. The page's drawing
// is tested in a browser (tests/replay).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "interpreter/export/ReplayPage.h"
#include "interpreter/session/Session.h"

namespace btsynth {
namespace {

namespace fs = std::filesystem;
using lang::RunStatus;

std::string readText(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// The data object of a page: the text of its btsynth-data script.
nlohmann::json pageData(const std::string& html) {
  const std::string open = R"(<script id="btsynth-data" type="application/json">)";
  const size_t a = html.find(open);
  EXPECT_NE(a, std::string::npos);
  EXPECT_EQ(html.find(open, a + 1), std::string::npos) << "one data script";
  const size_t b = html.find("</script>", a);
  const std::string text = html.substr(a + open.size(), b - a - open.size());
  EXPECT_EQ(text.find('<'), std::string::npos) << "every '<' of the data is escaped";
  return nlohmann::json::parse(text);
}

std::vector<int64_t> unRunLength(const nlohmann::json& rle) {
  std::vector<int64_t> out;
  for (size_t i = 0; i + 1 < rle.size(); i += 2)
    for (int64_t k = 0; k < rle[i + 1].get<int64_t>(); ++k) out.push_back(rle[i].get<int64_t>());
  return out;
}

fs::path tmpDir(const std::string& name) {
  fs::path d = fs::path(EXPORT_TEST_TMP) / ("replay_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Strings that would end or confuse a <script> stay data.
TEST(ReplayPage, TraceLinesComeBackAsTheyWereWritten) {
  const std::vector<std::string> lines = {
      R"J({"t":0.0,"ev":"fact","fact":"</script><script>alert(1)</script>","value":true})J",
      R"J({"t":0.1,"ev":"emit","event":"<!--<script>"})J"};
  interp::ReplayPageResult page = interp::replayPage({"t <b>", &lines, nullptr});
  ASSERT_TRUE(page.ok()) << page.error;
  EXPECT_EQ(page.html.find("/*BTSYNTH_DATA*/"), std::string::npos);
  const nlohmann::json data = pageData(page.html);
  EXPECT_EQ(data["format"], "btsynth-replay");
  EXPECT_EQ(data["title"], "t <b>");
  ASSERT_EQ(data["trace"].size(), 2u);
  EXPECT_EQ(data["trace"][0], nlohmann::json::parse(lines[0]));
  EXPECT_EQ(data["trace"][1], nlohmann::json::parse(lines[1]));
  EXPECT_TRUE(data["winning"].is_null());
  const std::vector<std::string> bad = {"{\"t\":0}", "[1]"};
  EXPECT_EQ(interp::replayPage({"", &bad, nullptr}).error, "trace line 2 is not a JSON object");
}

// export replay ... with winning m: the trace so far, and m's safe set and
// layers equal to what `show winning` is made from.
TEST(ReplayPage, ExportReplayCarriesTheTraceAndTheWinningSet) {
  const fs::path dir = tmpDir("export");
  std::ostringstream out, err;
  interp::SessionOptions options;
  options.traceNodes = true;
  interp::Session session(options, out, err);
  const std::string page = (dir / "run.html").string();
  const RunStatus st = session.runSource(lang::SourceBuffer(
      "<test>", "world 3 by 4\nobstacle (2,2)\nregion T = (3,4)\nregion Z = (1,3)\nrobot R at (1,1)\n"
                "action MoveTo(p) pre - eff at(R, p)\nmission m: G !Z & F T\nrun\n"
                "export replay \"" + page + "\" with winning m\n"));
  ASSERT_EQ(st, RunStatus::Ok) << err.str();
  const nlohmann::json data = pageData(readText(page));
  // Every trace line, in order, with the tree and node states.
  const auto& lines = session.traceLines();
  ASSERT_EQ(data["trace"].size(), lines.size());
  for (size_t i = 0; i < lines.size(); ++i) EXPECT_EQ(data["trace"][i], nlohmann::json::parse(lines[i])) << i;
  size_t trees = 0, nodes = 0;
  for (const auto& l : data["trace"]) {
    trees += l["ev"] == "tree";
    nodes += l["ev"] == "nodes";
  }
  EXPECT_GE(trees, 1u);
  EXPECT_GE(nodes, 2u);
  const nlohmann::json& w = data["winning"];
  EXPECT_EQ(w["mission"], "m");
  EXPECT_EQ(w["rows"], 3);
  EXPECT_EQ(w["cols"], 4);
  EXPECT_EQ(w["start"], nlohmann::json::array({1, 1}));
  EXPECT_EQ(w["realizable"], true);
  // Row-major from (1,1): the obstacle (2,2) and the zone (1,3) are unsafe.
  std::vector<int64_t> safe = unRunLength(w["safe"]);
  ASSERT_EQ(safe.size(), 12u);
  EXPECT_EQ(safe[0 * 4 + 2], 0);   // (1,3): Z
  EXPECT_EQ(safe[1 * 4 + 1], 0);   // (2,2): the obstacle
  EXPECT_EQ(safe[2 * 4 + 3], 1);   // (3,4): T
  ASSERT_EQ(w["legs"].size(), 1u);
  EXPECT_EQ(w["legs"][0]["action"], "MoveTo(T)");
  std::vector<int64_t> layer = unRunLength(w["legs"][0]["layers"]);
  ASSERT_EQ(layer.size(), 12u);
  EXPECT_EQ(layer[2 * 4 + 3], 0);   // T itself
  EXPECT_EQ(layer[2 * 4 + 2], 1);   // (3,3): one move away
  EXPECT_EQ(layer[0 * 4 + 2], -1);  // Z is outside the attractor
  EXPECT_EQ(layer[0], 5);           // (1,1): down, down, right x3
}

// btsynth --replay: the trace's first bad line is named as `check` names it;
// a missing trace and another extension are errors; nothing is written.
TEST(ReplayPage, ReplayOfASavedTrace) {
  const fs::path dir = tmpDir("saved");
  const fs::path trace = dir / "t.jsonl", page = dir / "t.html";
  {
    std::ofstream f(trace);
    f << R"J({"t":0.0,"ev":"world","rows":2,"cols":2})J" << "\n\n"
      << R"J({"t":0.0,"ev":"cell","robot":"R","cell":[1,1]})J" << "\n";
  }
  EXPECT_EQ(interp::writeReplayOfTrace(trace.string(), page.string()), std::nullopt);
  const nlohmann::json data = pageData(readText(page));
  EXPECT_EQ(data["trace"].size(), 2u) << "the blank line is skipped";
  EXPECT_EQ(data["title"], "t.jsonl");
  {
    std::ofstream f(trace, std::ios::app);
    f << R"J({"t":0.1,"ev":"cell","robot":"R"})J" << "\n";
  }
  fs::remove(page);
  EXPECT_EQ(interp::writeReplayOfTrace(trace.string(), page.string()).value_or(""),
            trace.string() + ":4: cell: missing field 'cell'");
  EXPECT_FALSE(fs::exists(page));
  EXPECT_EQ(interp::writeReplayOfTrace((dir / "none.jsonl").string(), page.string()).value_or(""),
            "cannot read the trace '" + (dir / "none.jsonl").string() + "': No such file or directory");
  EXPECT_EQ(interp::writeReplayOfTrace(trace.string(), (dir / "t.png").string()).value_or(""),
            "the replay page is one HTML file: '" + (dir / "t.png").string() + "' must end in .html");
}

}  // namespace
}  // namespace btsynth

namespace btsynth {
namespace {

// --trace-nodes only adds lines: the checker's report of a run is the same
// with and without them (docs/trace-check.md, "What is read").
TEST(ReplayPage, NodeStatesChangeNoVerdict) {
  auto report = [](bool nodes) {
    std::ostringstream out, err;
    interp::SessionOptions options;
    options.traceNodes = nodes;
    interp::Session session(options, out, err);
    const RunStatus st = session.runSource(lang::SourceBuffer(
        "<test>", "load \"" + std::string(BTSYNTH_SOURCE_DIR) + "/samples/03_reaction.bts\"\ncheck patrol\n"));
    EXPECT_EQ(st, RunStatus::Ok) << err.str();
    size_t extra = 0;
    for (const auto& l : session.traceLines())
      extra += l.find("\"ev\":\"tree\"") != std::string::npos || l.find("\"ev\":\"nodes\"") != std::string::npos;
    return std::pair{out.str(), extra};
  };
  const auto [with, added] = report(true);
  const auto [without, none] = report(false);
  EXPECT_GT(added, 3u);
  EXPECT_EQ(none, 0u);
  EXPECT_EQ(with, without);
  EXPECT_NE(with.find("  ok   "), std::string::npos) << with;
}

}  // namespace
}  // namespace btsynth
