// SPDX-License-Identifier: GPL-3.0-or-later
// End to end on random worlds: the session's verdict for G !RZ & F goal
// must match the brute-force attractor (BruteForce.h) exactly, and every
// mission it calls realizable must, when run under several seeds, give a
// trace that the checker finds satisfies it.
#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "BruteForce.h"
#include "CoreTestUtil.h"

namespace btsynth::interp::test {
namespace {

struct Scene {
  std::string text;        // the script up to (not including) the mission
  std::vector<std::string> rows;   // for makeWorld: '.', '#', '~'
  int moves = 4;
  std::vector<bool> rz;    // per cell
  uint32_t start = 0, goal = 0;
};

std::string cell(int32_t cols, uint32_t c) {
  return "(" + std::to_string(c / uint32_t(cols) + 1) + "," + std::to_string(c % uint32_t(cols) + 1) + ")";
}

Scene randomScene(uint32_t seed) {
  std::mt19937 rng(seed);
  Scene s;
  const int32_t rows = int32_t(2 + rng() % 5), cols = int32_t(2 + rng() % 5);
  s.moves = rng() % 2 ? 8 : 4;
  const size_t n = size_t(rows) * size_t(cols);
  std::vector<char> kind(n, '.');
  s.rz.assign(n, false);
  for (size_t c = 0; c < n; ++c) {
    const unsigned roll = rng() % 100;
    kind[c] = roll < 15 ? '#' : roll < 30 ? '~' : '.';
    s.rz[c] = kind[c] != '#' && rng() % 100 < 10;
  }
  // The robot stands on a free cell; make one if the dice left none.
  std::vector<uint32_t> open;
  for (uint32_t c = 0; c < n; ++c)
    if (kind[c] != '#') open.push_back(c);
  if (open.empty()) { kind[0] = '.'; open.push_back(0); }
  s.start = open[rng() % open.size()];
  s.goal = uint32_t(rng() % n);
  for (int32_t r = 0; r < rows; ++r) s.rows.emplace_back(kind.begin() + r * cols, kind.begin() + (r + 1) * cols);

  std::ostringstream t;
  t << "world " << rows << " by " << cols << (s.moves == 8 ? " moves 8" : "") << "\n";
  std::string obstacles, slippery, rz;
  for (uint32_t c = 0; c < n; ++c) {
    if (kind[c] == '#') obstacles += " " + cell(cols, c);
    if (kind[c] == '~') slippery += " " + cell(cols, c);
    if (s.rz[c]) rz += " " + cell(cols, c);
  }
  if (!obstacles.empty()) t << "obstacle" << obstacles << "\n";
  if (!slippery.empty()) t << "slippery" << slippery << "\n";
  if (!rz.empty()) t << "region RZ =" << rz << "\n";
  t << "region goal = " << cell(cols, s.goal) << "\n";
  t << "robot R at " << cell(cols, s.start) << " radius 0.3\n";
  t << "action MoveTo(p)  pre -  eff at(R, p)\n";
  s.text = t.str();
  return s;
}

bool anyRz(const Scene& s) {
  for (bool b : s.rz)
    if (b) return true;
  return false;
}

TEST(MissionProperty, ReachVerdictMatchesBruteForceAndRunsSatisfy) {
  size_t realizable = 0, unrealizable = 0, runs = 0;
  for (uint32_t seed = 1; seed <= 400; ++seed) {
    Scene s = randomScene(seed);
    SCOPED_TRACE("seed " + std::to_string(seed) + "\n" + s.text);
    const std::string mission = anyRz(s) ? "G !RZ & F at(R, goal)" : "F at(R, goal)";

    TextWorld w = makeWorld(s.rows, s.moves, 0.3);
    BruteGame b(*w.world);
    Cells safe(w.cells()), target(w.cells(), false);
    for (uint32_t c = 0; c < w.cells(); ++c) safe[c] = b.isFree(c) && !s.rz[c];
    target[s.goal] = true;
    const bool expect = safe[s.start] && b.reach(safe, target).cells[s.start];

    for (uint64_t runSeed = 1; runSeed <= 3; ++runSeed) {
      SessionOptions o;
      o.seed = runSeed;
      auto r = runSession(s.text + "mission m: " + mission + "\nrun 1000 ticks\ncheck m\n", o);
      ASSERT_EQ(r.status, RunStatus::Ok) << r.err << r.out;
      const bool got = r.linesStarting("UNREALIZABLE: ").empty();
      ASSERT_EQ(got, expect) << r.out;
      if (!got) {
        ++unrealizable;
        // Issue 15: the environment's answer replays as a violated run.
        auto c = runSession(s.text + "mission m: " + mission + "\nshow counter m\n", o);
        ASSERT_NE(c.out.find("\n  ok   grid: "), std::string::npos) << c.out;
        ASSERT_NE(c.out.find("\nm: VIOLATED ("), std::string::npos) << c.out;
        break;   // the verdict does not depend on the run's seed
      }
      ++runs;
      bool verdict = false;
      for (const auto& l : r.lines()) {
        ASSERT_EQ(l.rfind("  FAIL", 0), std::string::npos) << r.out;
        verdict = verdict || l.rfind("m: satisfied (", 0) == 0;
      }
      ASSERT_TRUE(verdict) << r.out;
      if (runSeed == 1) ++realizable;
    }
  }
  // Both verdicts must be common, or the comparison proves little.
  EXPECT_GE(realizable, 100u);
  EXPECT_GE(unrealizable, 100u);
  EXPECT_EQ(runs, 3 * realizable);
}

// Random patrols: when the session calls G !RZ & G F a & G F b realizable,
// two cycles under three seeds satisfy it.
TEST(MissionProperty, RealizablePatrolsSatisfyTheirChecks) {
  size_t realizable = 0, refused = 0;
  for (uint32_t seed = 5001; seed <= 5200; ++seed) {
    Scene s = randomScene(seed);
    std::mt19937 rng(seed);
    const size_t n = s.rz.size();
    const int32_t cols = int32_t(s.rows[0].size());
    const std::string extra = "region a = " + cell(cols, uint32_t(rng() % n)) + "\nregion b = " +
                              cell(cols, uint32_t(rng() % n)) + "\n" +
                              "action TakeImage(p)  pre at(R, p)  emits image(p)  takes 1\n";
    const std::string mission = std::string(anyRz(s) ? "G !RZ & " : "") + "GF image(a) & GF image(b)";
    SCOPED_TRACE("seed " + std::to_string(seed) + "\n" + s.text + extra + mission);
    bool counted = false;
    for (uint64_t runSeed = 1; runSeed <= 3; ++runSeed) {
      SessionOptions o;
      o.seed = runSeed;
      auto r = runSession(s.text + extra + "mission m: " + mission + "\nrun 2 cycles\ncheck m\n", o);
      if (r.status == RunStatus::Error) {
        // 'run 2 cycles' refuses only when the mission was not queued.
        ASSERT_NE(r.out.find("  UNREALIZABLE: "), std::string::npos) << r.err << r.out;
        // Issue 15: the environment's answer, with TakeImage's emits in
        // the run, replays as a violated run.
        auto c = runSession(s.text + extra + "mission m: " + mission + "\nshow counter m\n", o);
        ASSERT_NE(c.out.find("\n  ok   grid: "), std::string::npos) << c.out;
        ASSERT_NE(c.out.find("\nm: VIOLATED ("), std::string::npos) << c.out;
        ++refused;
        break;
      }
      if (!counted) { ++realizable; counted = true; }
      bool verdict = false;
      for (const auto& l : r.lines()) {
        ASSERT_EQ(l.rfind("  FAIL", 0), std::string::npos) << r.out;
        verdict = verdict || l.rfind("m: satisfied so far (", 0) == 0;
      }
      ASSERT_TRUE(verdict) << r.out;
      ASSERT_NE(r.out.find("m completes cycle 2"), std::string::npos) << r.out;
    }
  }
  EXPECT_GE(realizable, 40u);
  EXPECT_GE(refused, 20u);
}


// Random patrols with a reaction: an alarm raised at random times sends the
// robot to base; whenever the session calls the mission realizable, every
// alarm is answered and both patrol points keep being visited.
TEST(MissionProperty, RealizableReactionsAnswerEveryAlarm) {
  size_t realizable = 0, answered = 0;
  for (uint32_t seed = 7001; seed <= 7200; ++seed) {
    Scene s = randomScene(seed);
    std::mt19937 rng(seed);
    const size_t n = s.rz.size();
    const int32_t cols = int32_t(s.rows[0].size());
    // a and b may coincide: b's place is then guarded by its move, since a
    // reaction can take the robot away (Execution.ReactionFalsifiesABareCondition).
    const uint32_t a = uint32_t(rng() % n);
    const uint32_t b = uint32_t(rng() % n);   // the same cell twice is allowed
    std::string extra = "region a = " + cell(cols, a) + "\nregion b = " + cell(cols, b) +
                        "\nregion base = " + cell(cols, uint32_t(rng() % n)) +
                        "\ninput alarm\naction TakeImage(p)  pre at(R, p)  emits image(p)  takes 1\n";
    const std::string mission =
        std::string(anyRz(s) ? "G !RZ & " : "") + "G (alarm -> F at(R, base)) & GF image(a) & GF image(b)";
    std::string alarms;
    for (int k = 0; k < 3; ++k) {
      const unsigned at = 1 + rng() % 300;   // tenths of a second
      alarms += "at " + std::to_string(at / 10) + "." + std::to_string(at % 10) + " s set alarm true\n";
      alarms += "at " + std::to_string((at + 2) / 10) + "." + std::to_string((at + 2) % 10) + " s set alarm false\n";
    }
    SCOPED_TRACE("seed " + std::to_string(seed) + "\n" + s.text + extra + "mission m: " + mission + "\n" + alarms);
    bool counted = false;
    for (uint64_t runSeed = 1; runSeed <= 2; ++runSeed) {
      SessionOptions o;
      o.seed = runSeed;
      auto r = runSession(s.text + extra + "mission m: " + mission + "\n" + alarms + "run 60 s\ncheck m\n", o);
      ASSERT_EQ(r.status, RunStatus::Ok) << r.err << r.out;
      // Refused, or undecided (refused as the tree answers, realizable
      // without the reaction): not run.
      if (!r.linesStarting("UNREALIZABLE: ").empty() || !r.linesStarting("UNDECIDED: ").empty()) break;
      if (!counted) { ++realizable; counted = true; }
      bool verdict = false;
      for (const auto& l : r.lines()) {
        ASSERT_EQ(l.rfind("  FAIL", 0), std::string::npos) << r.out;
        ASSERT_EQ(l.find("FAILED"), std::string::npos) << r.out;
        verdict = verdict || l.rfind("m: satisfied so far (", 0) == 0;
        answered += l.find("answered at") != std::string::npos;
      }
      ASSERT_TRUE(verdict) << r.out;
    }
  }
  EXPECT_GE(realizable, 30u);
  EXPECT_GE(answered, 30u);
}


// Random deliveries with Table 1's bank (one or two objects, one arm),
// then a patrol queued behind: when realizable, the runs pass `check`.
TEST(MissionProperty, RealizableDeliveriesSatisfyTheirChecks) {
  size_t realizable = 0, refused = 0;
  for (uint32_t seed = 9001; seed <= 9150; ++seed) {
    Scene s = randomScene(seed);
    std::mt19937 rng(seed);
    const size_t n = s.rz.size();
    const int32_t cols = int32_t(s.rows[0].size());
    std::vector<uint32_t> open;
    for (uint32_t c = 0; c < n; ++c)
      if (s.rows[c / uint32_t(cols)][c % uint32_t(cols)] != '#') open.push_back(c);
    auto anyOpen = [&] { return open[rng() % open.size()]; };
    const bool two = rng() % 2;
    std::string extra = "region T1 = " + cell(cols, anyOpen()) + "\nregion T2 = " + cell(cols, anyOpen()) +
                        "\nobject O1 at " + cell(cols, anyOpen()) + "\n" +
                        (two ? "object O2 at " + cell(cols, anyOpen()) + "\n" : std::string()) +
                        "fact free(R)\n"
                        "action Pick(o, p)    pre free(R), at(R, p), at(o, p)   eff holding(R, o), !at(o, p), !free(R)  takes 1\n"
                        "action Place(o, t)   pre at(R, t), holding(R, o)       eff at(o, t), free(R), !holding(R, o)   takes 1\n"
                        "action TakeImage(p)  pre at(R, p)                      emits image(p)                          takes 1\n";
    const std::string rz = anyRz(s) ? "G !RZ & " : "";
    const std::string d = rz + "F at(O1, T1)" + (two ? " & F at(O2, T2)" : "");
    const std::string q = rz + "GF image(T1) & GF image(T2)";
    const std::string script = s.text + extra + "mission d: " + d + "\nmission q: " + q + "\nrun\ncheck d\nrun 1 cycles\ncheck q\n";
    SCOPED_TRACE("seed " + std::to_string(seed) + "\n" + script);
    for (uint64_t runSeed = 1; runSeed <= 2; ++runSeed) {
      SessionOptions o;
      o.seed = runSeed;
      auto r = runSession(script, o);
      if (r.out.find("UNREALIZABLE") != std::string::npos || r.out.find("UNDECIDED") != std::string::npos ||
          r.status == RunStatus::Error) {
        // Refused missions must say why: unrealizable, undecided (refused
        // in every order of its F goals, each alone realizable), or a
        // synthesis error.
        ASSERT_TRUE(r.out.find("  UNREALIZABLE: ") != std::string::npos ||
                    r.out.find("  UNDECIDED: ") != std::string::npos ||
                    r.err.find("error: cannot synthesize") != std::string::npos ||
                    r.err.find("error: no mission named") != std::string::npos ||
                    r.err.find("needs a G F mission") != std::string::npos)
            << r.err << r.out;
        // Issue 15: a refused delivery's counter-run (Pick and Place in it)
        // replays as a violated run.
        auto c = runSession(s.text + extra + "mission d: " + d + "\nshow counter d\n", o);
        if (c.out.find("  UNREALIZABLE: ") != std::string::npos) {
          ASSERT_NE(c.out.find("\n  ok   grid: "), std::string::npos) << c.out;
          ASSERT_NE(c.out.find("\nd: VIOLATED ("), std::string::npos) << c.out;
          ++refused;
        }
        break;
      }
      if (runSeed == 1) ++realizable;
      size_t verdicts = 0;
      for (const auto& l : r.lines()) {
        ASSERT_EQ(l.rfind("  FAIL", 0), std::string::npos) << r.out;
        ASSERT_EQ(l.find("FAILED"), std::string::npos) << r.out;
        verdicts += l.rfind("d: satisfied (", 0) == 0 || l.rfind("q: satisfied so far (", 0) == 0;
      }
      ASSERT_EQ(verdicts, 2u) << r.out;
    }
  }
  EXPECT_GE(realizable, 30u);
  EXPECT_GE(refused, 5u);
}

}  // namespace
}  // namespace btsynth::interp::test
