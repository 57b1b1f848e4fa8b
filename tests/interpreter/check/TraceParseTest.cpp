// SPDX-License-Identifier: GPL-3.0-or-later
// Reading traces: every kind into its struct, every bad line into an error
// with its line number, hostile input without a crash.
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include <nlohmann/json.hpp>

#include "interpreter/check/Trace.h"

namespace btsynth::check {
namespace {

TraceError errorOf(std::string_view line) {
  auto r = parseTraceLine(line, 7);
  EXPECT_TRUE(std::holds_alternative<TraceError>(r)) << line;
  if (auto* e = std::get_if<TraceError>(&r)) return *e;
  return {};
}

TraceEvent eventOf(std::string_view line) {
  auto r = parseTraceLine(line, 3);
  if (auto* e = std::get_if<TraceError>(&r)) ADD_FAILURE() << line << ": " << e->message;
  if (auto* e = std::get_if<TraceEvent>(&r)) return *e;
  return {};
}

TEST(TraceParse, WorldLineWithProjectFields) {
  TraceEvent e = eventOf(
      R"J({"t":0,"ev":"world","rows":7,"cols":9,"cell":1.5,"moves":8,"blocked":[[2,3],[2,2],[2,2]],)J"
      R"J("regions":{"RZ1":[[5,2]],"T":[[6,9],[6,8]]},"slippery":[[3,5]],"tick":0.1,"inputs":["alarm"],)J"
      R"J("robots":[{"name":"R","radius":0.3,"speed":1.0}]})J");
  EXPECT_EQ(e.line, 3u);
  EXPECT_EQ(e.t, 0.0);
  auto* w = std::get_if<WorldEvent>(&e.body);
  ASSERT_NE(w, nullptr);
  const TraceWorld& world = *w->world;
  EXPECT_EQ(world.rows, 7);
  EXPECT_EQ(world.cols, 9);
  EXPECT_EQ(world.cellSide, 1.5);
  EXPECT_EQ(world.moves, 8);
  EXPECT_EQ(world.blocked, (std::vector<GridCell>{{2, 2}, {2, 3}}));   // sorted, unique
  ASSERT_NE(world.region("T"), nullptr);
  EXPECT_EQ(*world.region("T"), (std::vector<GridCell>{{6, 8}, {6, 9}}));
  EXPECT_EQ(world.region("nope"), nullptr);
  EXPECT_TRUE(world.isSlippery({3, 5}));
  EXPECT_FALSE(world.isSlippery({3, 6}));
  EXPECT_TRUE(world.isBlocked({2, 3}));
  EXPECT_TRUE(world.inside({7, 9}));
  EXPECT_FALSE(world.inside({8, 1}));
  EXPECT_FALSE(world.inside({0, 1}));
  EXPECT_TRUE(world.hasInput("alarm"));
  ASSERT_EQ(world.robots.size(), 1u);
  EXPECT_EQ(world.robots[0].name, "R");
  EXPECT_EQ(world.robots[0].radius, 0.3);
  EXPECT_EQ(world.robots[0].speed, 1.0);
}

TEST(TraceParse, WorldDefaults) {
  TraceEvent e = eventOf(R"J({"t":0,"ev":"world","rows":2,"cols":3})J");
  const TraceWorld& w = *std::get<WorldEvent>(e.body).world;
  EXPECT_EQ(w.moves, 4);
  EXPECT_EQ(w.tick, 0.1);
  EXPECT_EQ(w.cellSide, 1.0);
  EXPECT_TRUE(w.blocked.empty());
  EXPECT_TRUE(w.robots.empty());
}

TEST(TraceParse, EveryKind) {
  auto m = std::get<MissionEvent>(eventOf(
      R"J({"t":0,"ev":"mission","name":"phi1","formula":"G !RZ1 & F at(O, T)","status":"synthesized","bt_nodes":12})J").body);
  EXPECT_EQ(m.name, "phi1");
  EXPECT_EQ(m.formula, "G !RZ1 & F at(O, T)");
  EXPECT_EQ(m.status, "synthesized");
  EXPECT_EQ(m.btNodes, 12);
  auto w = std::get<WinningEvent>(eventOf(
      R"J({"t":0,"ev":"winning","mission":"reach","cells":0,"realizable":false,"reason":"walled in"})J").body);
  EXPECT_EQ(w.mission, "reach");
  EXPECT_FALSE(w.realizable);
  EXPECT_EQ(w.reason, "walled in");
  EXPECT_EQ(std::get<StartEvent>(eventOf(R"J({"t":0.5,"ev":"start","mission":"m"})J").body).mission, "m");
  EXPECT_EQ(std::get<DoneEvent>(eventOf(R"J({"t":1,"ev":"done","mission":"m","cycles":3})J").body).cycles, 3);
  auto a = std::get<ActionEvent>(eventOf(R"J({"t":1,"ev":"action","robot":"R","action":"Pick(O, (1,1))","status":"start"})J").body);
  EXPECT_EQ(a.action, "Pick(O, (1,1))");
  auto c = std::get<CellEvent>(eventOf(R"J({"t":1,"ev":"cell","robot":"R","cell":[7,1]})J").body);
  EXPECT_EQ(c.cell, (GridCell{7, 1}));
  auto mv = std::get<MoveEvent>(eventOf(R"J({"t":1,"ev":"move","robot":"R","from":[7,1],"to":[6,1]})J").body);
  EXPECT_EQ(mv.from, (GridCell{7, 1}));
  EXPECT_EQ(mv.to, (GridCell{6, 1}));
  EXPECT_EQ(mv.intended, (GridCell{6, 1}));   // absent: as `to`
  auto mv2 = std::get<MoveEvent>(
      eventOf(R"J({"t":1,"ev":"move","robot":"R","from":[3,5],"to":[4,5],"intended":[3,6]})J").body);
  EXPECT_EQ(mv2.intended, (GridCell{3, 6}));
  auto f = std::get<FactEvent>(eventOf(R"J({"t":0,"ev":"fact","fact":"at(O, (1,1))","value":true})J").body);
  EXPECT_EQ(f.fact, "at(O, (1,1))");
  EXPECT_TRUE(f.value);
  EXPECT_EQ(std::get<EmitEvent>(eventOf(R"J({"t":2,"ev":"emit","event":"image(p1)"})J").body).event, "image(p1)");
  auto in = std::get<InputEvent>(eventOf(R"J({"t":2,"ev":"input","name":"alarm","value":false})J").body);
  EXPECT_EQ(in.name, "alarm");
  EXPECT_FALSE(in.value);
  auto k = std::get<CollisionEvent>(eventOf(R"J({"t":2,"ev":"collision","robot":"R","with":"box 1"})J").body);
  EXPECT_EQ(k.with, "box 1");
  EXPECT_EQ(std::get<ErrorEvent>(eventOf(R"J({"t":2,"ev":"error","message":"boom"})J").body).message, "boom");
  // New kinds and fields are allowed by the contract.
  EXPECT_EQ(std::get<OtherEvent>(eventOf(R"J({"t":2,"ev":"snapshot","file":"a.png"})J").body).ev, "snapshot");
  EXPECT_EQ(std::get<StartEvent>(eventOf(R"J({"t":2,"ev":"start","mission":"m","extra":[1,{}]})J").body).mission, "m");
}

TEST(TraceParse, MalformedLinesAreErrorsWithTheirMessage) {
  EXPECT_EQ(errorOf("not json").message, "not valid JSON (at byte 2)");
  EXPECT_EQ(errorOf("not json").line, 7u);
  EXPECT_EQ(errorOf(R"J({"t":0,"ev":"start","mission":"m")J").message, "not valid JSON (at byte 34)");
  EXPECT_EQ(errorOf("[1,2]").message, "expected a JSON object");
  EXPECT_EQ(errorOf(R"J({"t":0})J").message, "missing field 'ev'");
  EXPECT_EQ(errorOf(R"J({"t":0,"ev":3})J").message, "field 'ev' must be a string");
  EXPECT_EQ(errorOf(R"J({"ev":"start","mission":"m"})J").message, "start: missing field 't'");
  EXPECT_EQ(errorOf(R"J({"t":"0","ev":"start","mission":"m"})J").message, "start: field 't' must be a finite number");
  EXPECT_EQ(errorOf(R"J({"t":0,"ev":"start"})J").message, "start: missing field 'mission'");
  EXPECT_EQ(errorOf(R"J({"t":0,"ev":"cell","robot":5,"cell":[1,1]})J").message, "cell: field 'robot' must be a string");
  EXPECT_EQ(errorOf(R"J({"t":0,"ev":"cell","robot":"R","cell":[1,1.5]})J").message,
            "cell: field 'cell' must be [row, col] with integer row and col");
  EXPECT_EQ(errorOf(R"J({"t":0,"ev":"cell","robot":"R","cell":[1,1,1]})J").message,
            "cell: field 'cell' must be [row, col] with integer row and col");
  EXPECT_EQ(errorOf(R"J({"t":0,"ev":"cell","robot":"R","cell":{"r":1}})J").message,
            "cell: field 'cell' must be [row, col] with integer row and col");
  EXPECT_EQ(errorOf(R"J({"t":0,"ev":"move","robot":"R","from":[1,1]})J").message, "move: missing field 'to'");
  EXPECT_EQ(errorOf(R"J({"t":0,"ev":"fact","fact":"free(R)","value":1})J").message,
            "fact: field 'value' must be true or false");
  EXPECT_EQ(errorOf(R"J({"t":0,"ev":"world","rows":0,"cols":3})J").message,
            "world: field 'rows' must be an integer from 1 to 1000000000");
  EXPECT_EQ(errorOf(R"J({"t":0,"ev":"world","rows":2,"cols":3,"moves":6})J").message, "world: field 'moves' must be 4 or 8");
  EXPECT_EQ(errorOf(R"J({"t":0,"ev":"world","rows":2,"cols":3,"moves":"8"})J").message, "world: field 'moves' must be 4 or 8");
  EXPECT_EQ(errorOf(R"J({"t":0,"ev":"world","rows":2,"cols":3,"tick":0})J").message, "world: field 'tick' must be positive");
  EXPECT_EQ(errorOf(R"J({"t":0,"ev":"world","rows":2,"cols":3,"regions":{"A":[[1]]}})J").message,
            "world: field 'regions' region 'A' must be a list of [row, col]");
  EXPECT_EQ(errorOf(R"J({"t":0,"ev":"world","rows":2,"cols":3,"regions":[]})J").message,
            "world: field 'regions' must be an object of region name: [[row, col], ...]");
  EXPECT_EQ(errorOf(R"J({"t":0,"ev":"world","rows":2,"cols":3,"robots":[{"radius":1}]})J").message,
            "world: field 'robots' each robot needs a string 'name'");
  EXPECT_EQ(errorOf(R"J({"t":0,"ev":"world","rows":2,"cols":3,"inputs":[1]})J").message,
            "world: field 'inputs' must be a list of strings");
  EXPECT_EQ(errorOf(R"J({"t":0,"ev":"done","mission":"m","cycles":-1})J").message,
            "done: field 'cycles' must be an integer from 0 to 9223372036854775807");
}

// --trace-nodes lines: ids in preorder from 0, parents earlier, known states.
TEST(TraceParse, TreeAndNodesLines) {
  EXPECT_EQ(errorOf(R"J({"t":0,"ev":"tree","mission":"m"})J").message, "tree: missing field 'nodes'");
  EXPECT_EQ(errorOf(R"J({"t":0,"ev":"tree","mission":"m","nodes":[{"id":1,"kind":"Action","parent":-1}]})J").message,
            "tree: field 'nodes' node 0 must have 'id' 0");
  EXPECT_EQ(errorOf(R"J({"t":0,"ev":"tree","mission":"m","nodes":[{"id":0,"kind":"Action","parent":0}]})J").message,
            "tree: field 'nodes' node 0: 'parent' must be an earlier node (-1 for the root only)");
  EXPECT_EQ(errorOf(R"J({"t":0,"ev":"tree","mission":"m","nodes":[{"id":0,"kind":"Fallback","parent":-1},)J"
                    R"J({"id":1,"kind":"Action","parent":-1}]})J").message,
            "tree: field 'nodes' node 1: 'parent' must be an earlier node (-1 for the root only)");
  EXPECT_EQ(errorOf(R"J({"t":0,"ev":"tree","mission":"m","nodes":[{"id":0,"kind":3,"parent":-1}]})J").message,
            "tree: field 'nodes' node 0: 'kind' and 'label' must be strings");
  EXPECT_EQ(errorOf(R"J({"t":0,"ev":"nodes","mission":"m","set":[[0,"done"]]})J").message,
            "nodes: field 'set' state 'done' must be idle, running, success or failure");
  EXPECT_EQ(errorOf(R"J({"t":0,"ev":"nodes","mission":"m","set":[[-1,"idle"]]})J").message,
            "nodes: field 'set' must be a list of [id, state]");
  EXPECT_EQ(errorOf(R"J({"t":0,"ev":"nodes","mission":"m","set":{}})J").message,
            "nodes: field 'set' must be a list of [id, state]");
  // A label may be absent (an empty label).
  auto ok = check::parseTraceLine(R"J({"t":0,"ev":"tree","mission":"m","nodes":[{"id":0,"kind":"Fallback","parent":-1}]})J", 1);
  ASSERT_TRUE(std::holds_alternative<check::TraceEvent>(ok));
  EXPECT_EQ(std::get<check::TreeEvent>(std::get<check::TraceEvent>(ok).body).nodes.at(0).label, "");
}

TEST(TraceParse, HugeNumbers) {
  EXPECT_EQ(errorOf(R"J({"t":1e999,"ev":"start","mission":"m"})J").message, "not valid JSON (a number out of range)");
  EXPECT_EQ(errorOf(R"J({"t":0,"ev":"cell","robot":"R","cell":[18446744073709551615,1]})J").message,
            "cell: field 'cell' must be [row, col] with integer row and col");
  EXPECT_EQ(errorOf(R"J({"t":0,"ev":"cell","robot":"R","cell":[-9223372036854775808,1]})J").message,
            "cell: field 'cell' must be [row, col] with integer row and col");
  EXPECT_EQ(errorOf(R"J({"t":0,"ev":"world","rows":1e300,"cols":3})J").message,
            "world: field 'rows' must be an integer from 1 to 1000000000");
  EXPECT_EQ(errorOf(R"J({"t":0,"ev":"world","rows":123456789012345678901234567890,"cols":3})J").message,
            "world: field 'rows' must be an integer from 1 to 1000000000");
  // A huge but finite time is a time; the grid rules judge it.
  EXPECT_EQ(eventOf(R"J({"t":1e300,"ev":"start","mission":"m"})J").t, 1e300);
}

TEST(TraceParse, DeepNestingIsRefusedBeforeParsing) {
  std::string deep = R"J({"t":0,"ev":"start","mission":"m","x":)J" + std::string(200000, '[') +
                     std::string(200000, ']') + "}";
  EXPECT_EQ(errorOf(deep).message, "JSON nested deeper than 64 levels");
  // Brackets inside strings do not count.
  TraceEvent e = eventOf(R"J({"t":0,"ev":"error","message":")J" + std::string(1000, '[') + R"J("})J");
  EXPECT_EQ(std::get<ErrorEvent>(e.body).message, std::string(1000, '['));
  std::string unbalanced = std::string(100, '{');
  EXPECT_EQ(errorOf(unbalanced).message, "JSON nested deeper than 64 levels");
}

TEST(TraceParse, TextNumbersLinesAndSkipsBlankOnes) {
  TraceParseResult r = parseTraceText(
      "{\"t\":0,\"ev\":\"start\",\"mission\":\"a\"}\n"
      "\n"
      "   \r\n"
      "{\"t\":0,\"ev\":\"start\"}\n"
      "{\"t\":0.1,\"ev\":\"done\",\"mission\":\"a\",\"cycles\":0}\r\n"
      "{\"t\":0.2,\"ev\":");   // cut short by a crash
  EXPECT_EQ(r.lines, 6u);
  ASSERT_EQ(r.events.size(), 2u);
  EXPECT_EQ(r.events[0].line, 1u);
  EXPECT_EQ(r.events[1].line, 5u);
  ASSERT_EQ(r.errors.size(), 2u);
  EXPECT_EQ(r.errors[0].line, 4u);
  EXPECT_EQ(r.errors[0].message, "start: missing field 'mission'");
  EXPECT_EQ(r.errors[1].line, 6u);
  EXPECT_EQ(r.errors[1].message, "not valid JSON (at byte 15)");   // the end of the line
  EXPECT_FALSE(r.ok());
}

TEST(TraceParse, LinesAndJsonValues) {
  TraceParseResult r = parseTraceLines({R"J({"t":0,"ev":"start","mission":"a"})J", "", R"J({"t":1,"ev":"emit","event":"x"})J"});
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.events.size(), 2u);
  EXPECT_EQ(r.events[1].line, 3u);
  auto j = nlohmann::json::parse(R"J({"t":2,"ev":"input","name":"alarm","value":true})J");
  auto e = parseTraceEvent(j, 9);
  ASSERT_TRUE(std::holds_alternative<TraceEvent>(e));
  EXPECT_EQ(std::get<TraceEvent>(e).line, 9u);
  EXPECT_TRUE(std::get<InputEvent>(std::get<TraceEvent>(e).body).value);
}

TEST(TraceParse, MissingFileIsOneErrorAtLineZero) {
  TraceParseResult r = parseTraceFile("/nonexistent/dir/trace.jsonl");
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_EQ(r.errors[0].line, 0u);
  EXPECT_EQ(r.errors[0].message, "cannot open trace file '/nonexistent/dir/trace.jsonl'");
}

TEST(TraceParse, FileRoundTrip) {
  std::string path = std::string(CHECK_TEST_TMP) + "/parse_roundtrip.jsonl";
  {
    std::ofstream out(path);
    out << R"J({"t":0,"ev":"start","mission":"a"})J" << "\n" << R"J({"t":0.1,"ev":"done","mission":"a"})J" << "\n";
  }
  TraceParseResult r = parseTraceFile(path);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.events.size(), 2u);
  EXPECT_EQ(std::get<DoneEvent>(r.events[1].body).cycles, 0);
}

// Random bytes and random mutations of good lines: every line is either an
// event or an error with its own line number.
TEST(TraceParse, FuzzNeverCrashes) {
  std::mt19937 rng(12345);
  const std::vector<std::string> seeds = {
      R"J({"t":0,"ev":"world","rows":3,"cols":4,"blocked":[[2,2]],"regions":{"A":[[1,1]]},"robots":[{"name":"R"}]})J",
      R"J({"t":0.1,"ev":"move","robot":"R","from":[1,1],"to":[1,2],"intended":[1,2]})J",
      R"J({"t":0.2,"ev":"fact","fact":"at(O, (1,1))","value":true})J",
  };
  const std::string alphabet = "{}[]\":,0123456789.eE-+tfnrueals \\x";
  std::vector<std::string> lines;
  for (int i = 0; i < 3000; ++i) {
    std::string s = seeds[rng() % seeds.size()];
    int edits = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < edits && !s.empty(); ++k) {
      size_t pos = rng() % s.size();
      switch (rng() % 3) {
        case 0: s[pos] = alphabet[rng() % alphabet.size()]; break;
        case 1: s.erase(pos, 1); break;
        default: s.insert(pos, 1, alphabet[rng() % alphabet.size()]); break;
      }
    }
    lines.push_back(std::move(s));
  }
  TraceParseResult r = parseTraceLines(lines);
  EXPECT_EQ(r.events.size() + r.errors.size() + 0, lines.size() - static_cast<size_t>(std::count_if(
      lines.begin(), lines.end(), [](const std::string& l) { return l.find_first_not_of(" \t\r\n") == std::string::npos; })));
  EXPECT_GT(r.errors.size(), 1000u);   // most mutations break the line
  size_t previous = 0;
  for (const TraceError& e : r.errors) {
    EXPECT_GT(e.line, previous);
    EXPECT_LE(e.line, lines.size());
    EXPECT_FALSE(e.message.empty());
    previous = e.line;
  }
}

}  // namespace
}  // namespace btsynth::check
