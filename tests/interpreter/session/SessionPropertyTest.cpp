// SPDX-License-Identifier: GPL-3.0-or-later
// The online guarantee as a property: random small worlds (slippery cells,
// inputs, objects), random interleavings of declarations, removals,
// missions, cancels, runs, steps and inputs, each session fed one statement
// at a time as the prompt feeds it. Every trace is re-read by the
// independent checker (interpreter/check), which must accept it: no
// violated run, no grid rule broken, and no mission that failed unless a
// change of the session caused it (a `failed` line with after_change).
//
// Short mode (the suite): 300 sessions. Long mode:
//   BTSYNTH_SESSIONS=100000 build/tests/interpreter/session/session_tests
//     --gtest_filter='SessionProperty.*'
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "interpreter/check/Trace.h"
#include "interpreter/check/TraceCheck.h"
#include "interpreter/session/Session.h"
#include "lang/Source.h"

namespace btsynth::interp {
namespace {

class ScriptMaker {
 public:
  // withAgent: an environment agent (issue 12) joins right after the robot,
  // and the missions are mostly of the forms solved with one.
  explicit ScriptMaker(uint64_t seed, bool withAgent = false) : rng_(seed), agent_(withAgent) {}

  // The statements of one session, one entry each.
  std::vector<std::string> make() {
    std::vector<std::string> s;
    rows_ = pick(3, 7);
    cols_ = pick(3, 7);
    s.push_back("world " + std::to_string(rows_) + " by " + std::to_string(cols_) +
                (coin() ? " moves 8" : ""));
    for (const char* name : {"Z1", "Z2", "T1", "T2", "T3"}) s.push_back(std::string("region ") + name + " = " + cell());
    s.push_back("input alarm");
    s.push_back("input i1");
    s.push_back("robot R at " + cell());
    if (agent_)
      s.push_back("agent B at " + cell() + (coin() ? " moves 4" : " moves 8") + " every " + std::to_string(pick(1, 3)) +
                  (coin() ? " chases R" : "") + (coin() ? " radius 0.45" : ""));
    s.push_back("action MoveTo(p) pre - eff at(R, p)");
    s.push_back("action Pick(o, p) pre at(R, p), at(o, p) eff holding(R, o), !at(o, p)");
    s.push_back("action Place(o, t) pre at(R, t), holding(R, o) eff at(o, t), !holding(R, o)");
    s.push_back("action Flash() pre at(R, T3) emits flash(R)");
    s.push_back("action Charge() pre at(R, T1) eff ready(R)");
    s.push_back("action Go() pre ready(R) eff went(R)");
    // A mission first, then changes between short runs, so that changes
    // mostly meet a mission that is on its way.
    s.push_back("mission m" + std::to_string(++missions_) + ": " + formula());
    const int steps = pick(6, 22);
    for (int i = 0; i < steps; ++i) {
      s.push_back(step());
      if (coin()) s.push_back("step " + std::to_string(pick(1, 12)));
    }
    s.push_back("run 30 s");
    return s;
  }

 private:
  int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  bool coin() { return pick(0, 1) == 1; }
  std::string cell() { return "(" + std::to_string(pick(1, rows_)) + "," + std::to_string(pick(1, cols_)) + ")"; }

  std::string formula() {
    // With an agent: G, F and G F of places (the product solves them), and
    // now and then another form (UNDECIDED: it never runs).
    static const char* kAgentForms[] = {
        "F T1", "G !Z1 & F T2", "G !Z1 & G !Z2 & F T1 & F T2", "G !Z1 & G F T1 & G F T2", "G F T3",
        "F T1 & G F T2", "G !Z2 & F T3 & F T1",
        // G conjuncts that read the agent (the change checks read it where
        // it is and where its step ends: found in review).
        "G !(at(B, Z1) & Z1) & F T1", "G (near(R, B) -> !Z2) & G F T1 & G F T2",
    };
    if (agent_ && pick(0, 5) != 0) return kAgentForms[pick(0, int(std::size(kAgentForms)) - 1)];
    static const char* kForms[] = {
        "F T1",
        "G !Z1 & F T2",
        "G !Z1 & G !Z2 & F T1 & F T2",
        "G !Z1 & G F T1 & G F T2",
        "G (alarm -> F T3)",
        "G (alarm -> F T1) & F T2",
        "G (alarm -> X !Z1) & F T2",
        "G ((alarm | i1) -> X !Z2) & G !Z1 & F T3",
        "F at(O1, T2)",
        "G !Z1 & F at(O1, T1)",
        "F flash(R)",
        "G (i1 -> G !Z2) & F T1",
        // Issue 15: G (q -> G s) with a place for q, solved in two phases
        // (s may fail until the robot has been in T2; online changes and
        // re-plans must keep the latch).
        "G (T2 -> G !Z1) & F T2 & F T1",
        "G (T3 -> G !Z2) & G F T3 & G F T1",
        // A next-step response on a place: owed where the robot arrives
        // (or, at rest, at the next tick) whatever a change does to q.
        "G (T2 -> X !Z1) & F T1",
        "G (T3 -> X !Z2) & G F T3 & G F T1",
        "F T1 & F went(R)",
        "G !ready(R) & F T2",
    };
    return kForms[pick(0, int(std::size(kForms)) - 1)];
  }

  std::string step() {
    switch (pick(0, 22)) {
      case 0: case 1: case 16: case 17: return "obstacle " + cell();
      case 2: return "obstacle wall" + std::to_string(++walls_) + " = " + cell() + " " + cell();
      case 3: return "remove obstacle " + cell();
      case 4: return walls_ ? "remove obstacle wall" + std::to_string(pick(1, walls_)) : "step";
      case 5: return "slippery " + cell();
      case 6: return "remove slippery " + cell();
      case 7: return "object O" + std::to_string(++objects_) + " at " + cell();
      case 8: case 9: case 10: return "mission m" + std::to_string(++missions_) + ": " + formula();
      case 11: return missions_ ? "cancel m" + std::to_string(pick(1, missions_)) : "step";
      case 12: return "run " + std::to_string(pick(1, 3)) + " s";
      case 13: return "step " + std::to_string(pick(1, 7));
      case 14: return std::string("set ") + (coin() ? "alarm" : "i1") + (coin() ? " true" : " false");
      case 18: return "region T" + std::to_string(pick(1, 3)) + " = " + cell();   // redefined
      case 15: case 22: {
        // Redefined onto the robot's cell and the one it is arriving at
        // (@here, @next: filled in from the last run's report), where a
        // change meets the running mission's commitments (found in review).
        static const char* kNames[] = {"Z1", "Z2", "T2", "T3"};
        static const char* kAims[] = {"@here", "@next", "@here @next"};
        return std::string("region ") + kNames[pick(0, 3)] + " = " + kAims[pick(0, 2)] + (coin() ? " " + cell() : "");
      }
      case 19: return objects_ ? "object O" + std::to_string(pick(1, objects_)) + " at " + cell() : "step";   // moved
      case 20: return objects_ ? "remove object O" + std::to_string(pick(1, objects_)) : "step";
      case 21: return "remove fact ready(R)";
      default: return "fact ready(R)";
    }
  }

  std::mt19937_64 rng_;
  bool agent_ = false;
  int rows_ = 3, cols_ = 3;
  int walls_ = 0, objects_ = 0, missions_ = 0;
};

// @here and @next in a statement: the robot's cell and the cell it is
// arriving at, as the last "ran N ticks ...; R at (r,c) (moving to (r,c))"
// report said ((1,1) before any).
void fillAims(std::string& statement, const std::string& output) {
  if (statement.find('@') == std::string::npos) return;
  std::string here = "(1,1)", next;
  const size_t at = output.rfind("; R at (");
  if (at != std::string::npos) {
    const size_t open = at + 7, close = output.find(')', open);
    here = output.substr(open, close - open + 1);
    const std::string moving = " (moving to (";
    if (output.compare(close + 1, moving.size(), moving) == 0) {
      const size_t o2 = close + moving.size(), c2 = output.find(')', o2);
      next = output.substr(o2, c2 - o2 + 1);
    }
  }
  if (next.empty()) next = here;
  for (auto [key, value] : {std::pair<std::string, std::string>{"@here", here}, {"@next", next}})
    for (size_t i; (i = statement.find(key)) != std::string::npos;) statement.replace(i, key.size(), value);
}

uint64_t sessionCount() {
  if (const char* n = std::getenv("BTSYNTH_SESSIONS")) return std::strtoull(n, nullptr, 10);
  return 300;
}

void checkRandomSessions(bool withAgent, uint64_t count) {
  namespace fs = std::filesystem;
  const fs::path trace = fs::temp_directory_path() / ("btsynth_session_property_" + std::to_string(getpid()) + ".jsonl");
  uint64_t failedAfterChange = 0, replans = 0, ran = 0;
  std::map<std::string, uint64_t> codes;   // failure codes seen (trace `code`)
  for (uint64_t seed = 1; seed <= count; ++seed) {
    ScriptMaker maker(seed, withAgent);
    const std::vector<std::string> script = maker.make();
    SessionOptions options;
    options.seed = seed;
    options.tracePath = trace.string();
    std::ostringstream out, err;
    {
      Session session(options, out, err);
      ASSERT_FALSE(session.startupError()) << *session.startupError();
      for (std::string statement : script) {
        fillAims(statement, out.str());
        session.runSource(lang::SourceBuffer("<session>", statement));   // errors are allowed: they change nothing
      }
    }
    check::TraceParseResult parsed = check::parseTraceFile(trace.string());
    check::TraceCheckResult checked = check::checkTrace(parsed, "session");
    std::string text;
    for (const auto& st : script) text += st + "\n";
    ASSERT_TRUE(checked.ok) << "seed " << seed << "\n--- script\n" << text << "--- checker\n" << checked.report
                            << "--- output\n" << out.str() << err.str();
    for (const auto& run : checked.runs) {
      ++ran;
      failedAfterChange += run.verdict == check::MissionVerdict::Failed;
    }
    for (const auto& e : parsed.events) {
      if (std::holds_alternative<check::ReplanEvent>(e.body)) ++replans;
      // The executor's own alarms (asserts in a release build) are bugs too.
      if (const auto* err = std::get_if<check::ErrorEvent>(&e.body)) {
        ASSERT_EQ(err->message.find("(a bug)"), std::string::npos) << "seed " << seed << ": " << err->message;
      }
      // Every failure says why: a code and words, and a code that says a
      // bug (the robot left its winning set, touched an obstacle, its tree
      // failed) never appears.
      std::string code;
      if (const auto* a = std::get_if<check::ActionEvent>(&e.body); a && a->status == "failure") {
        ASSERT_FALSE(a->code.empty() || a->reason.empty()) << "seed " << seed << ": line " << e.line << "\n" << text;
        code = a->code;
      }
      if (const auto* st = std::get_if<check::StopEvent>(&e.body)) {
        ASSERT_FALSE(st->code.empty() || st->reason.empty()) << "seed " << seed << ": line " << e.line << "\n" << text;
        code = st->code;
      }
      if (!code.empty()) {
        ASSERT_TRUE(code != "left_winning_set" && code != "collision" && code != "tree_failed")
            << "seed " << seed << ": " << code << "\n" << text;
        ++codes[code];
      }
    }
  }
  fs::remove(trace);
  // The generator must exercise what it claims to: runs, re-plans, and
  // missions stopped by a change.
  EXPECT_GT(ran, count / 2);
  EXPECT_GT(replans, count / 10);
  std::cout << "[ sessions ] " << count << (withAgent ? " sessions with an agent, " : " sessions, ") << ran << " mission runs checked, " << replans
            << " re-plans, " << failedAfterChange << " runs failed after a change; failure codes:";
  for (const auto& [code, n] : codes) std::cout << " " << code << " " << n;
  std::cout << "\n";
}

TEST(SessionProperty, EveryRunOfARandomSessionPassesTheChecker) { checkRandomSessions(false, sessionCount()); }

// Issue 12: the same with an environment agent (free or chasing, 4 or 8
// moves, every 1 to 3 steps, two footprints): every run keeps away from it
// as the checker judges (no meeting, no touch), whatever the changes.
TEST(SessionProperty, EveryRunWithAnAgentPassesTheChecker) { checkRandomSessions(true, sessionCount() / 2); }

}  // namespace
}  // namespace btsynth::interp
