// SPDX-License-Identifier: GPL-3.0-or-later
// What the writer writes, the reader reads: one round trip per event kind.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "interpreter/check/Trace.h"
#include "interpreter/trace/TraceWriter.h"

namespace btsynth {
namespace {

using interp::SimTime;
using interp::TraceWriter;

// Writes `body` at 12.3 s, reads the line back and returns what was read.
check::TraceEvent roundTrip(const check::EventBody& body, std::string* line = nullptr) {
  TraceWriter w;
  w.write(SimTime::ofTicks(123), body);
  EXPECT_EQ(w.lines().size(), 1u);
  if (line) *line = w.lines().back();
  auto parsed = check::parseTraceLine(w.lines().back(), 1);
  if (auto* e = std::get_if<check::TraceError>(&parsed)) {
    ADD_FAILURE() << "the reader refused the writer's line: " << e->message << "\n  " << w.lines().back();
    return {};
  }
  check::TraceEvent ev = std::get<check::TraceEvent>(parsed);
  EXPECT_EQ(ev.t, 12.3);
  return ev;
}

template <class T>
void expectRoundTrip(const T& e, const char* writtenAs = nullptr) {
  std::string line;
  check::TraceEvent back = roundTrip(check::EventBody(e), &line);
  const T* read = std::get_if<T>(&back.body);
  ASSERT_NE(read, nullptr) << "read back as another kind: " << line;
  EXPECT_TRUE(*read == e) << line;
  if (writtenAs) EXPECT_EQ(line, writtenAs);
}

TEST(TraceRoundTrip, World) {
  auto w = std::make_shared<check::TraceWorld>();
  w->rows = 4;
  w->cols = 5;
  w->cellSide = 0.5;
  w->moves = 8;
  w->blocked = {{1, 2}, {3, 3}};
  w->regions = {{"A", {{1, 1}}}, {"Z", {{2, 2}, {2, 3}}}};
  w->slippery = {{4, 5}};
  w->tick = 0.1;
  w->inputs = {"alarm", "door"};
  w->robots = {{"R", 0.2, 1.5}};
  expectRoundTrip(check::WorldEvent{w},
                  R"J({"t":12.3,"ev":"world","rows":4,"cols":5,"cell":0.5,"moves":8,"blocked":[[1,2],[3,3]],)J"
                  R"J("regions":{"A":[[1,1]],"Z":[[2,2],[2,3]]},"slippery":[[4,5]],"tick":0.1,)J"
                  R"J("inputs":["alarm","door"],"robots":[{"name":"R","radius":0.2,"speed":1.5}]})J");
  expectRoundTrip(check::WorldEvent{std::make_shared<check::TraceWorld>(check::TraceWorld{.rows = 1, .cols = 1})});
  // Agents (issue 12): written only where there are some.
  w->agents = {{"B", {4, 5}, 0.25, 8, 2, "R", ""}, {"F", {1, 1}, 0.3, 4, 1, "", "A"}};
  expectRoundTrip(check::WorldEvent{w},
                  R"J({"t":12.3,"ev":"world","rows":4,"cols":5,"cell":0.5,"moves":8,"blocked":[[1,2],[3,3]],)J"
                  R"J("regions":{"A":[[1,1]],"Z":[[2,2],[2,3]]},"slippery":[[4,5]],"tick":0.1,)J"
                  R"J("inputs":["alarm","door"],"robots":[{"name":"R","radius":0.2,"speed":1.5}],)J"
                  R"J("agents":[{"name":"B","cell":[4,5],"radius":0.25,"moves":8,"every":2,"chases":"R"},)J"
                  R"J({"name":"F","cell":[1,1],"radius":0.3,"moves":4,"every":1,"region":"A"}]})J");
}

TEST(TraceRoundTrip, Mission) {
  expectRoundTrip(check::MissionEvent{.name = "m", .formula = "F at(R, A)", .status = "synthesized", .btNodes = 7},
                  R"J({"t":12.3,"ev":"mission","name":"m","formula":"F at(R, A)","status":"synthesized","bt_nodes":7})J");
  expectRoundTrip(check::MissionEvent{"m", "G !Z", "synthesized", "R", 3},
                  R"J({"t":12.3,"ev":"mission","name":"m","formula":"G !Z","status":"synthesized","robot":"R","bt_nodes":3})J");
}

TEST(TraceRoundTrip, Winning) {
  expectRoundTrip(check::WinningEvent{"m", 17, true, ""},
                  R"J({"t":12.3,"ev":"winning","mission":"m","cells":17,"realizable":true})J");
  expectRoundTrip(check::WinningEvent{"m", 0, false, "the target is walled in"},
                  R"J({"t":12.3,"ev":"winning","mission":"m","cells":0,"realizable":false,)J"
                  R"J("reason":"the target is walled in"})J");
}

TEST(TraceRoundTrip, Replan) {
  expectRoundTrip(check::ReplanEvent{"m", "adding obstacle (2,2)", true, 9, ""},
                  R"J({"t":12.3,"ev":"replan","mission":"m","cause":"adding obstacle (2,2)","realizable":true,"cells":9})J");
  expectRoundTrip(check::ReplanEvent{"m", "x", false, 0, "walled in"});
  expectRoundTrip(check::ReplanEvent{.mission = "q", .cause = "x", .realizable = true, .cells = 4, .queued = true},
                  R"J({"t":12.3,"ev":"replan","mission":"q","cause":"x","realizable":true,"cells":4,"queued":true})J");
}

TEST(TraceRoundTrip, Loop) {
  expectRoundTrip(check::LoopEvent{4.5}, R"J({"t":12.3,"ev":"loop","from":4.5})J");
}

TEST(TraceRoundTrip, StartAndDone) {
  expectRoundTrip(check::StartEvent{"m"}, R"J({"t":12.3,"ev":"start","mission":"m"})J");
  expectRoundTrip(check::DoneEvent{"m", 2}, R"J({"t":12.3,"ev":"done","mission":"m","cycles":2})J");
}

TEST(TraceRoundTrip, FailedAndCancelled) {
  expectRoundTrip(check::StopEvent{"m", "walled in", false, true},
                  R"J({"t":12.3,"ev":"failed","mission":"m","reason":"walled in","after_change":true})J");
  expectRoundTrip(check::StopEvent{"m", "cancelled while queued", true, false},
                  R"J({"t":12.3,"ev":"cancelled","mission":"m","reason":"cancelled while queued","after_change":false})J");
  expectRoundTrip(check::StopEvent{"m", "unrealizable after obstacle (2,2): walled in", false, true, "unrealizable_after_change"},
                  R"J({"t":12.3,"ev":"failed","mission":"m","reason":"unrealizable after obstacle (2,2): walled in",)J"
                  R"J("after_change":true,"code":"unrealizable_after_change"})J");
}

TEST(TraceRoundTrip, End) {
  expectRoundTrip(check::EndEvent{"done", 42}, R"J({"t":12.3,"ev":"end","reason":"done","ticks":42})J");
}

TEST(TraceRoundTrip, Action) {
  expectRoundTrip(check::ActionEvent{"R", "MoveTo(A)", "start"},
                  R"J({"t":12.3,"ev":"action","robot":"R","action":"MoveTo(A)","status":"start"})J");
  expectRoundTrip(check::ActionEvent{"R", "Pick(o)", "failure", true},
                  R"J({"t":12.3,"ev":"action","robot":"R","action":"Pick(o)","status":"failure","halted":true})J");
  expectRoundTrip(check::ActionEvent{"R", "MoveTo(A)", "failure", true, "halted_by_reaction",
                                     "the reaction G (alarm -> F B) comes first"},
                  R"J({"t":12.3,"ev":"action","robot":"R","action":"MoveTo(A)","status":"failure","halted":true,)J"
                  R"J("code":"halted_by_reaction","reason":"the reaction G (alarm -> F B) comes first"})J");
}

TEST(TraceRoundTrip, TreeAndNodes) {
  expectRoundTrip(check::TreeEvent{"m", {{0, "ReactiveFallback", "", -1}, {1, "Condition", "T", 0}, {2, "Action", "MoveTo(T)", 0}}},
                  R"J({"t":12.3,"ev":"tree","mission":"m","nodes":[{"id":0,"kind":"ReactiveFallback","label":"","parent":-1},)J"
                  R"J({"id":1,"kind":"Condition","label":"T","parent":0},{"id":2,"kind":"Action","label":"MoveTo(T)","parent":0}]})J");
  expectRoundTrip(check::NodesEvent{"m", {{0, "running"}, {1, "failure"}, {2, "running"}}},
                  R"J({"t":12.3,"ev":"nodes","mission":"m","set":[[0,"running"],[1,"failure"],[2,"running"]]})J");
  expectRoundTrip(check::NodesEvent{"m", {}}, R"J({"t":12.3,"ev":"nodes","mission":"m","set":[]})J");
}

TEST(TraceRoundTrip, CellAndMove) {
  expectRoundTrip(check::CellEvent{"R", {3, 4}}, R"J({"t":12.3,"ev":"cell","robot":"R","cell":[3,4]})J");
  expectRoundTrip(check::CellEvent{"", {5, 4}, "B"}, R"J({"t":12.3,"ev":"cell","agent":"B","cell":[5,4]})J");
  expectRoundTrip(check::MoveEvent{"R", {1, 1}, {2, 1}, {1, 2}},
                  R"J({"t":12.3,"ev":"move","robot":"R","from":[1,1],"to":[2,1],"intended":[1,2]})J");
}

TEST(TraceRoundTrip, FactEmitInput) {
  expectRoundTrip(check::FactEvent{"at(o, (2,2))", true}, R"J({"t":12.3,"ev":"fact","fact":"at(o, (2,2))","value":true})J");
  expectRoundTrip(check::FactEvent{"holding", false});
  expectRoundTrip(check::EmitEvent{"beep"}, R"J({"t":12.3,"ev":"emit","event":"beep"})J");
  expectRoundTrip(check::InputEvent{"alarm", true}, R"J({"t":12.3,"ev":"input","name":"alarm","value":true})J");
}

TEST(TraceRoundTrip, CollisionAndError) {
  expectRoundTrip(check::CollisionEvent{"R", "box b"}, R"J({"t":12.3,"ev":"collision","robot":"R","with":"box b"})J");
  expectRoundTrip(check::ErrorEvent{"quote \" and \\ and \n"},
                  R"J({"t":12.3,"ev":"error","message":"quote \" and \\ and \n"})J");
}

TEST(TraceRoundTrip, TextThatIsNotUtf8IsReplacedNotThrown) {
  std::string line;
  check::TraceEvent back = roundTrip(check::ErrorEvent{std::string("bad \xff byte")}, &line);
  ASSERT_NE(std::get_if<check::ErrorEvent>(&back.body), nullptr);
  EXPECT_EQ(std::get<check::ErrorEvent>(back.body).message, "bad \xEF\xBF\xBD byte");
}

TEST(TraceRoundTrip, TheFileHoldsTheLinesKeptForCheck) {
  const std::string path = ::testing::TempDir() + "/round_trip.jsonl";
  std::vector<std::string> kept;
  {
    TraceWriter w;
    ASSERT_FALSE(w.open(path).has_value());
    w.start(SimTime::ofTicks(0), {"m"});
    w.cell(SimTime::ofTicks(1), {"R", {1, 1}});
    w.done(SimTime::ofTicks(25), {"m", 0});
    kept = w.lines();
  }
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::string expected;
  for (const auto& l : kept) expected += l + "\n";
  EXPECT_EQ(text.str(), expected);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace btsynth
