// SPDX-License-Identifier: GPL-3.0-or-later
// Issue 15: btsynth's G F missions against the exact generalized Büchi game
// of a plain solver (BruteForce.h: Emerson–Lei, iterated from its
// definition), on many random small worlds — 4 and 8 moves, obstacles,
// ice, one or two zones, two to four targets of one or two cells. The
// verdict and the winning region must be equal in every world, and every
// mission called realizable must be won against an environment that
// picks every slide to hurt (--slides worst) and against seeded slides,
// as the trace checker confirms. Then the claims of the reasons (Cut.h)
// are re-checked against brute-force fixpoints.
//
// BTSYNTH_EXACT_WORLDS=N runs N worlds (default 2000: the suite's short
// mode; docs/semantics.md reports the long runs).
#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <random>
#include <regex>
#include <sstream>

#include "BruteForce.h"
#include "CoreTestUtil.h"
#include "interpreter/check/TraceCheck.h"
#include "interpreter/session/SessionState.h"
#include "interpreter/winning/Cut.h"
#include "interpreter/winning/VisitGame.h"

namespace btsynth::interp::test {
namespace {

uint32_t worldCount() { return caseCount("BTSYNTH_EXACT_WORLDS", 2000); }

struct Scene {
  int32_t rows = 0, cols = 0;
  std::string declarations;   // up to the mission
  std::string mission;        // its formula
  std::vector<std::vector<uint32_t>> zones, targets;
  uint32_t start = 0;
};

Scene randomScene(uint32_t seed) {
  std::mt19937 rng(seed);
  Scene s;
  const int32_t rows = int32_t(2 + rng() % 6), cols = int32_t(2 + rng() % 6);
  s.rows = rows;
  s.cols = cols;
  const uint32_t n = uint32_t(rows * cols);
  const bool eight = rng() % 2;
  std::ostringstream t;
  t << "world " << rows << " by " << cols << (eight ? " moves 8" : "") << "\n";
  std::vector<char> kind(n, '.');
  const unsigned blocked = rng() % 20, icy = rng() % 35;
  for (uint32_t c = 0; c < n; ++c) {
    const unsigned roll = rng() % 100;
    kind[c] = roll < blocked ? '#' : roll < blocked + icy ? '~' : '.';
  }
  std::vector<uint32_t> open;
  for (uint32_t c = 0; c < n; ++c)
    if (kind[c] != '#') open.push_back(c);
  if (open.empty()) { kind[0] = '.'; open.push_back(0); }
  std::string obstacles, slippery;
  for (uint32_t c = 0; c < n; ++c) {
    if (kind[c] == '#') obstacles += " " + cellText(s.cols, c);
    if (kind[c] == '~') slippery += " " + cellText(s.cols, c);
  }
  if (!obstacles.empty()) t << "obstacle" << obstacles << "\n";
  if (!slippery.empty()) t << "slippery" << slippery << "\n";
  auto someCells = [&](unsigned most) {
    std::vector<uint32_t> cells;
    for (unsigned k = 1 + rng() % most; k-- > 0;) cells.push_back(uint32_t(rng() % n));
    std::sort(cells.begin(), cells.end());
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
    return cells;
  };
  auto region = [&](const std::string& name, const std::vector<uint32_t>& cells) {
    t << "region " << name << " =";
    for (uint32_t c : cells) t << " " << cellText(s.cols, c);
    t << "\n";
  };
  for (unsigned z = 0, k = 1 + rng() % 2; z < k; ++z) {
    s.zones.push_back(someCells(3));
    region("Z" + std::to_string(z + 1), s.zones.back());
    s.mission += "G !Z" + std::to_string(z + 1) + " & ";
  }
  for (unsigned p = 0, k = 2 + rng() % 3; p < k; ++p) {
    s.targets.push_back(someCells(2));
    region("P" + std::to_string(p + 1), s.targets.back());
    s.mission += (p ? " & " : "") + std::string("GF P") + std::to_string(p + 1);
  }
  s.start = open[rng() % open.size()];
  t << "robot R at " << cellText(cols, s.start) << "\n";
  t << "action MoveTo(p)  pre -  eff at(R, p)\n";
  s.declarations = t.str();
  return s;
}

// A session that has run `script`, its output kept for failure messages.
struct Declared {
  std::ostringstream out, err;
  SessionState state{SessionOptions{}, out, err};
  bool ok;
  explicit Declared(const std::string& script)
      : ok(state.runSource(lang::SourceBuffer("t.bts", script)) == RunStatus::Ok) {}
  std::string output() const { return err.str() + out.str(); }
};

// The brute-force verdict and region of a scene, on the world its
// declarations built.
struct Expected {
  Cells region;
  bool realizable = false;
};

Expected solve(const Scene& s, const world::GridWorld& w) {
  BruteGame b(w);
  Cells safe(b.size(), true);
  for (const auto& z : s.zones)
    for (uint32_t c : z) safe[c] = false;
  std::vector<Cells> targets;
  for (const auto& p : s.targets) {
    Cells t(b.size(), false);
    for (uint32_t c : p) t[c] = true;
    targets.push_back(std::move(t));
  }
  Expected e;
  e.region = b.buchi(safe, targets);
  e.realizable = e.region[s.start];
  return e;
}

// The claims a reason's text makes about single cells, re-checked: "Zk at
// CELLS" names cells of zone k (the conjunct G !Zk forbids them), and "A may
// slide to B" names an icy A with B among its successors.
// A counter-run's trace as the checker reads it: violated, every grid rule
// (and the lasso) kept; fatal failures otherwise. `text`: the trace.
void expectViolated(const std::vector<std::string>& lines, const std::string& context, std::string* text = nullptr) {
  const auto parsed = check::parseTraceLines(lines);
  const check::CheckReport rep = check::checkMission(parsed.events, "m");
  std::string all;
  for (const auto& l : lines) all += l + "\n";
  if (text) *text = all;
  ASSERT_EQ(rep.verdict, check::MissionVerdict::Violated) << rep.text() << all << context;
  ASSERT_TRUE(rep.gridViolations.empty()) << rep.text() << all;
}

// A refused mission without a counter-run, counted by why
// (BTSYNTH_SHOW_NOTES=1 prints each).
void noteMissing(std::map<std::string, size_t>& notes, const std::string& why, const std::string& script,
                 const std::string& output) {
  notes[why] += 1;
  if (std::getenv("BTSYNTH_SHOW_NOTES")) std::printf("%s\n%s%s\n", why.c_str(), script.c_str(), output.c_str());
}

struct Claims {
  size_t zones = 0, slides = 0;
};

void checkClaims(const WinningResult& w, const Scene& s, const world::GridWorld& world, Claims& claims) {
  std::string text = w.reason;
  for (const auto& l : w.why) text += "\n" + l;
  const auto& spec = world.spec();
  auto cellAt = [&](const std::smatch& m, size_t i) {
    return spec.index(world::Cell{int32_t(std::stoi(m[i])), int32_t(std::stoi(m[i + 1]))});
  };
  static const std::regex zone(R"(Z(\d) at ((?:\(\d+,\d+\)(?:, )?)+))");
  for (std::sregex_iterator it(text.begin(), text.end(), zone), end; it != end; ++it) {
    const size_t k = size_t(std::stoi((*it)[1])) - 1;
    ASSERT_LT(k, s.zones.size()) << text;
    const std::string cells = (*it)[2];
    static const std::regex one(R"(\((\d+),(\d+)\))");
    for (std::sregex_iterator c(cells.begin(), cells.end(), one), e2; c != e2; ++c) {
      const uint32_t cell = cellAt(*c, 1);
      ASSERT_NE(std::find(s.zones[k].begin(), s.zones[k].end(), cell), s.zones[k].end())
          << "Z" << k + 1 << " does not hold " << (*c)[0] << ": " << text;
      ++claims.zones;
    }
  }
  static const std::regex slide(R"(\((\d+),(\d+)\) may slide to \((\d+),(\d+)\))");
  for (std::sregex_iterator it(text.begin(), text.end(), slide), end; it != end; ++it) {
    const uint32_t from = cellAt(*it, 1), to = cellAt(*it, 3);
    ASSERT_TRUE(world.isSlippery(from)) << text;
    bool successor = false;
    for (int d = 0; d < spec.moves; ++d)
      successor = successor || ((world.moveMask(from) >> d & 1) && world.neighbour(from, world::Dir(d)) == std::optional<CellIndex>(to));
    ASSERT_TRUE(successor) << text;
    ++claims.slides;
  }
}

TEST(ExactGame, RecurringMissionsMatchTheGeneralizedBuchiGame) {
  Claims claims;
  size_t realizable = 0, unrealizable = 0, restricted = 0, compared = 0, counters = 0, lassos = 0, legsRefused = 0;
  const uint32_t count = worldCount();
  for (uint32_t seed = 1; seed <= count; ++seed) {
    const Scene s = randomScene(seed);
    const std::string script = s.declarations + "mission m: " + s.mission + "\n";
    SCOPED_TRACE("seed " + std::to_string(seed) + "\n" + script);
    Declared d(script);
    ASSERT_TRUE(d.ok) << d.output();
    const MissionRecord* m = d.state.mission("m");
    ASSERT_NE(m, nullptr);
    const Expected e = solve(s, *d.state.world());
    ASSERT_EQ(m->winning.realizable, e.realizable) << d.output();
    // The region is the cycle's when the cycle moves to every target (it
    // skips a move the prediction says is done: the robot ends a cycle on
    // a target that another covers).
    size_t moves = 0;
    for (size_t i = m->synth.cycleSteps.begin; i < m->synth.cycleSteps.end; ++i)
      moves += m->synth.plan.actions[m->synth.plan.steps[i].action].isMotion();
    if (moves == s.targets.size()) {
      Cells got(e.region.size(), false);
      m->winning.region.forEach([&](CellIndex c) { got[c] = true; });
      ASSERT_EQ(got, e.region) << d.output();
      ++compared;
    }
    if (!e.realizable) {
      ++unrealizable;
      checkClaims(m->winning, s, *d.state.world(), claims);
      if (HasFatalFailure()) return;
      // The environment's answer replays as a run the checker finds
      // violated, with every grid rule kept.
      std::string why;
      auto lines = d.state.counterTrace(*m, why);
      ASSERT_TRUE(lines) << why << "\n" << d.output();
      expectViolated(*lines, d.output());
      if (HasFatalFailure()) return;
      counters += 1;
      lassos += m->winning.counter->loopFrom.has_value();
      continue;
    }
    ++realizable;
    restricted += !m->winning.restricted.empty();
    {
      // The paper's legs in order only (WinningRequest::exact = false):
      // how many of the games won it refused (the issue's 6.6 %).
      WinningRequest legs;
      legs.game = d.state.game();
      legs.model = &d.state.model();
      legs.spec = &m->spec;
      legs.mission = &m->synth;
      legs.startCells = m->startCells;
      legs.startState = m->startState;
      legs.exact = false;
      legsRefused += !getWinningRegion(legs).realizable;
    }
    std::string runOut;
    SessionOptions worst;
    worst.worstSlides = true;
    ASSERT_TRUE(runsSatisfy(script, worst, runOut)) << runOut;
    SessionOptions seeded;
    seeded.seed = seed;
    ASSERT_TRUE(runsSatisfy(script, seeded, runOut)) << runOut;
  }
  // Both verdicts, and the restricted ends, must be common enough for the
  // comparison to mean something.
  EXPECT_GE(realizable, count / 10);
  EXPECT_GE(unrealizable, count / 10);
  EXPECT_GE(restricted, count / 100);
  EXPECT_GE(compared, count / 2);
  EXPECT_EQ(counters, unrealizable);
  EXPECT_GE(claims.zones, count / 10);
  EXPECT_GE(claims.slides, count / 20);
  EXPECT_GE(lassos, count / 20);
  std::printf("claims re-checked: %zu zone cells, %zu slides\n", claims.zones, claims.slides);
  std::printf("the paper's legs method refused %zu of the %zu games won\n", legsRefused, realizable);
  std::printf("exact game: %u worlds, %zu realizable (%zu with restricted ends), %zu unrealizable (%zu counter-runs "
              "violated, %zu of them lassos), %zu regions compared\n",
              count, realizable, restricted, unrealizable, counters, lassos, compared);
}

// The issue's example: on the Q leg (2,3) has two layer-0 neighbours, and
// the legs-in-order method picked the icy (1,3), from which the next leg
// can slide into Z. The exact game ends the Q leg at (1,2) only.
TEST(ExactGame, TheIcyEndOfALegIsAvoided) {
  auto r = runSession(
      "world 4 by 3 moves 8\nslippery (1,3)\nregion P = (3,3)\nregion Q = (1,2) (1,3)\nregion Z = (2,2)\n"
      "robot R at (4,1)\naction MoveTo(p) pre - eff at(R, p)\nmission m: G !Z & G F P & G F Q\n"
      "run 3 cycles\ncheck m\n");
  ASSERT_EQ(r.status, RunStatus::Ok) << r.err << r.out;
  EXPECT_TRUE(r.hasLine("  winning set: 10 of 12 free cells; realizable from (4,1)")) << r.out;
  EXPECT_EQ(r.linesStarting("MoveTo(Q) succeeds at (1,3)").size(), 0u) << r.out;
  EXPECT_EQ(r.out.find("  FAIL"), std::string::npos) << r.out;
}

// ---- G (q -> G s), exactly --------------------------------------------------

// The product of the grid with one bit per G (q_k -> G s_k), "q_k has
// held": a state is c * 2^K + bits. The robot picks an action of c (stay or
// a move), the environment an outcome c', and the bits gain those whose q
// holds at c'. Safe: free, outside Z, and outside Y_k once bit k is set.
//
// With q_k reading an input (`input[k]`: q_k = Q_k & i_k, one input each),
// the environment may raise it at rest (the bit is set before the robot
// decides), on the way (the robot's move was chosen with the bit clear and
// ends with it set), or at the arrival, wherever Q_k holds; such a q
// surely holds nowhere.
// The bits of those games (MaskGame, PhasedInputGame): bit k is set once
// q_k has held, a state is c * 2^K + bits.
struct PhaseBits {
  std::vector<Cells> q, y;   // Q_k, Y_k
  std::vector<bool> input;
  uint32_t width() const { return uint32_t(1) << q.size(); }
  uint32_t bitsWhere(uint32_t c, bool inputs) const {
    uint32_t out = 0;
    for (size_t k = 0; k < q.size(); ++k)
      if (q[k][c] && input[k] == inputs) out |= uint32_t(1) << k;
    return out;
  }
  uint32_t forced(uint32_t c) const { return bitsWhere(c, false); }
  uint32_t raisable(uint32_t c) const { return bitsWhere(c, true); }
  uint32_t start(uint32_t c) const { return c * width() + forced(c); }
  // No Y_k of a set bit holds at c.
  bool keepsY(uint32_t c, uint32_t bits) const {
    for (size_t k = 0; k < y.size(); ++k)
      if ((bits >> k & 1) && y[k][c]) return false;
    return true;
  }
  // Cell sets as state sets: every bits of each cell.
  std::vector<Cells> overStates(const std::vector<Cells>& cellSets, uint32_t states) const {
    std::vector<Cells> out;
    for (const Cells& t : cellSets) {
      Cells f(states);
      for (uint32_t st = 0; st < states; ++st) f[st] = t[st / width()];
      out.push_back(std::move(f));
    }
    return out;
  }
  // Whether `ok` holds for bits | R, for every subset R of `free`.
  template <class F> static bool everyRaise(uint32_t bits, uint32_t free, F&& ok) {
    for (uint32_t r = free;; r = (r - 1) & free) {
      if (!ok(bits | r)) return false;
      if (!r) return true;
    }
  }
};

struct MaskGame : PhaseBits {
  const BruteGame& b;
  Cells z;
  uint32_t states() const { return uint32_t(b.size()) * width(); }
  bool safe(uint32_t st) const {
    const uint32_t c = st / width(), bits = st % width();
    return b.isFree(c) && !z[c] && keepsY(c, bits);
  }
  Cells cpre(const Cells& x) const {
    Cells out(states(), false);
    const uint32_t w = width();
    for (uint32_t st = 0; st < states(); ++st) {
      const uint32_t c = st / w, bits = st % w;
      // Raised at rest: the robot decides with those bits set.
      if (!everyRaise(bits, raisable(c) & ~bits, [&](uint32_t v) { return v == bits || x[c * w + v]; })) continue;
      for (const auto& a : b.actions(c)) {
        bool all = true;
        for (uint32_t n : a)
          all = all && everyRaise(bits | forced(n), (raisable(c) | raisable(n)) & ~bits,
                                  [&](uint32_t v) { return bool(x[n * w + v]); });
        if (all) { out[st] = true; break; }
      }
    }
    return out;
  }
  Cells buchi(const std::vector<Cells>& targets) const {
    Cells within(states());
    for (uint32_t st = 0; st < states(); ++st) within[st] = safe(st);
    return generalizedBuchi(within, overStates(targets, states()), [&](const Cells& x) { return cpre(x); }, within);
  }
  Cells reach(const Cells& target) const {
    const uint32_t w = width();
    Cells yy(states(), false);
    for (;;) {
      const Cells cy = cpre(yy);
      Cells grown(states());
      for (uint32_t st = 0; st < states(); ++st) {
        const uint32_t c = st / w, bits = st % w;
        // At the target the mission is done, but some q may rise at that instant.
        grown[st] = safe(st) && ((target[c] && everyRaise(bits, raisable(c) & ~bits,
                                                           [&](uint32_t v) { return safe(c * w + v); })) ||
                                 cy[st]);
      }
      if (grown == yy) return yy;
      yy = std::move(grown);
    }
  }
};

// Random worlds with G !Z1 & G (Q -> G !Y) and either F P1 or G F P1 & G F
// P2: btsynth's verdict equals the product game's, and every realizable
// mission is won against the worst slides, as the checker confirms.
TEST(ExactGame, PersistResponseMatchesTheOneBitGame) {
  size_t realizable = 0, unrealizable = 0, twoPhase = 0, counters = 0, inputRealizable = 0, inputTwoPhase = 0;
  std::map<std::string, size_t> notes;
  const uint32_t count = worldCount();
  for (uint32_t seed = 1; seed <= count; ++seed) {
    Scene s = randomScene(seed + 2000000);
    std::mt19937 rng(seed);
    const uint32_t n = uint32_t(s.rows * s.cols);
    auto cells = [&](unsigned most) {
      std::vector<uint32_t> v;
      for (unsigned k = 1 + rng() % most; k-- > 0;) v.push_back(uint32_t(rng() % n));
      return v;
    };
    const std::vector<uint32_t> q = cells(3), y = cells(4);
    const bool recurring = rng() % 2;
    const bool input = rng() % 2;
    const auto at = s.declarations.find("robot R at");
    std::string extra = "region Q =";
    for (uint32_t c : q) extra += " " + cellText(s.cols, c);
    extra += "\nregion Y =";
    for (uint32_t c : y) extra += " " + cellText(s.cols, c);
    extra += "\n";
    if (input) extra += "input i\n";
    const std::string decl = s.declarations.substr(0, at) + extra + s.declarations.substr(at);
    const std::string mission = std::string("G !Z1 & G (") + (input ? "Q & i" : "Q") + " -> G !Y) & " +
                                (recurring ? "GF P1 & GF P2" : "F P1");
    const std::string script = decl + "mission m: " + mission + "\n";
    SCOPED_TRACE("seed " + std::to_string(seed) + "\n" + script);
    Declared d(script);
    ASSERT_TRUE(d.ok) << d.output();
    const MissionRecord* m = d.state.mission("m");
    ASSERT_NE(m, nullptr);
    BruteGame b(*d.state.world());
    MaskGame g{{{Cells(n, false)}, {Cells(n, false)}, {input}}, b, Cells(n, false)};
    for (uint32_t c : q) g.q[0][c] = true;
    for (uint32_t c : y) g.y[0][c] = true;
    for (uint32_t c : s.zones[0]) g.z[c] = true;
    std::vector<Cells> targets;
    for (size_t k = 0; k < (recurring ? 2u : 1u); ++k) {
      Cells t(n, false);
      for (uint32_t c : s.targets[k]) t[c] = true;
      targets.push_back(std::move(t));
    }
    const Cells win = recurring ? g.buchi(targets) : g.reach(targets[0]);
    const bool expect = win[g.start(s.start)];
    ASSERT_EQ(m->winning.realizable, expect) << d.output();
    if (!expect) {
      ++unrealizable;
      // The environment's answer replays as a violated run, when made: the
      // exact game's refusals (two phases), not those checked as G s.
      std::string why;
      auto lines = d.state.counterTrace(*m, why);
      if (!lines) {
        noteMissing(notes, why, script, d.output());
        continue;
      }
      expectViolated(*lines, d.output());
      if (HasFatalFailure()) return;
      ++counters;
      continue;
    }
    ++realizable;
    twoPhase += !m->winning.laterPhases.empty();
    inputRealizable += input;
    inputTwoPhase += input && !m->winning.laterPhases.empty();
    std::string runOut;
    SessionOptions worst;
    worst.worstSlides = true;
    // An input q rises at seeded times, mid-move as likely as not.
    std::string schedule;
    if (input) {
      std::mt19937 times(seed * 3 + 11);
      for (int k = 0; k < 4; ++k)
        schedule += "at " + std::to_string(times() % 20) + "." + std::to_string(times() % 10) + " s set i " +
                    (k % 2 ? "false\n" : "true\n");
    }
    ASSERT_TRUE(runsSatisfy(script + schedule, worst, runOut, recurring)) << runOut;
  }
  EXPECT_GE(realizable, count / 20);
  EXPECT_GE(unrealizable, count / 10);
  EXPECT_GE(twoPhase, count / 200);
  for (const auto& [why, k] : notes) std::printf("  no counter-run (%zu): %s\n", k, why.c_str());
  std::printf("  counter-runs: %zu violated of %zu refused\n", counters, unrealizable);
  std::printf("  q reading an input: %zu realizable, %zu of them needing two phases\n", inputRealizable, inputTwoPhase);
  EXPECT_GE(inputTwoPhase, count / 400);
  EXPECT_GE(counters, unrealizable * 9 / 10);
  std::printf("G (q -> G s): %u worlds, %zu realizable (%zu needing two phases), %zu unrealizable\n", count,
              realizable, twoPhase, unrealizable);
}

// Random worlds with G !Z1, two or three G (Q_k -> G !Y_k) (each q reading
// an input one time in three) and either F P1 or G F P1 & G F P2: btsynth's
// verdict (solved in up to 2^3 phases) equals the product game's with a bit
// per conjunct, every realizable mission is won against the worst slides
// and the checker confirms it, and refusals replay as violated runs.
TEST(ExactGame, PersistResponsesMatchTheMaskGame) {
  size_t realizable = 0, unrealizable = 0, phased = 0, counters = 0, withInput = 0;
  std::map<std::string, size_t> notes;
  const uint32_t count = worldCount();
  for (uint32_t seed = 1; seed <= count; ++seed) {
    Scene s = randomScene(seed + 3000000);
    std::mt19937 rng(seed * 7 + 1);
    const uint32_t n = uint32_t(s.rows * s.cols);
    auto cells = [&](unsigned most) {
      std::vector<uint32_t> v;
      for (unsigned k = 1 + rng() % most; k-- > 0;) v.push_back(uint32_t(rng() % n));
      return v;
    };
    const size_t conjuncts = 2 + rng() % 2;
    const bool recurring = rng() % 2;
    std::vector<std::vector<uint32_t>> qs, ys;
    std::vector<bool> inputs;
    const auto at = s.declarations.find("robot R at");
    std::string extra, mission = "G !Z1";
    for (size_t k = 0; k < conjuncts; ++k) {
      qs.push_back(cells(3));
      ys.push_back(cells(4));
      inputs.push_back(rng() % 3 == 0);
      const std::string K = std::to_string(k + 1);
      extra += "region Q" + K + " =";
      for (uint32_t c : qs.back()) extra += " " + cellText(s.cols, c);
      extra += "\nregion Y" + K + " =";
      for (uint32_t c : ys.back()) extra += " " + cellText(s.cols, c);
      extra += "\n";
      if (inputs.back()) extra += "input i" + K + "\n";
      mission += " & G (Q" + K + (inputs.back() ? " & i" + K : "") + " -> G !Y" + K + ")";
    }
    mission += recurring ? " & GF P1 & GF P2" : " & F P1";
    const std::string decl = s.declarations.substr(0, at) + extra + s.declarations.substr(at);
    const std::string script = decl + "mission m: " + mission + "\n";
    SCOPED_TRACE("seed " + std::to_string(seed) + "\n" + script);
    Declared d(script);
    ASSERT_TRUE(d.ok) << d.output();
    const MissionRecord* m = d.state.mission("m");
    ASSERT_NE(m, nullptr);
    BruteGame b(*d.state.world());
    MaskGame g{{{}, {}, inputs}, b, Cells(n, false)};
    for (size_t k = 0; k < conjuncts; ++k) {
      g.q.emplace_back(n, false);
      g.y.emplace_back(n, false);
      for (uint32_t c : qs[k]) g.q[k][c] = true;
      for (uint32_t c : ys[k]) g.y[k][c] = true;
    }
    for (uint32_t c : s.zones[0]) g.z[c] = true;
    std::vector<Cells> targets;
    for (size_t k = 0; k < (recurring ? 2u : 1u); ++k) {
      Cells t(n, false);
      for (uint32_t c : s.targets[k]) t[c] = true;
      targets.push_back(std::move(t));
    }
    const Cells win = recurring ? g.buchi(targets) : g.reach(targets[0]);
    const bool expect = win[g.start(s.start)];
    ASSERT_FALSE(m->winning.undecided) << d.output();
    ASSERT_EQ(m->winning.realizable, expect) << d.output();
    if (!expect) {
      ++unrealizable;
      std::string why;
      auto lines = d.state.counterTrace(*m, why);
      if (!lines) {
        noteMissing(notes, why, script, d.output());
        continue;
      }
      expectViolated(*lines, d.output());
      if (HasFatalFailure()) return;
      ++counters;
      continue;
    }
    ++realizable;
    phased += !m->winning.laterPhases.empty();
    const bool anyInput = std::find(inputs.begin(), inputs.end(), true) != inputs.end();
    withInput += anyInput;
    std::string runOut;
    SessionOptions worst;
    worst.worstSlides = true;
    // Each input rises at seeded times, mid-move as likely as not.
    std::string schedule;
    std::mt19937 times(seed * 3 + 11);
    for (size_t k = 0; k < conjuncts; ++k)
      if (inputs[k])
        for (int j = 0; j < 2; ++j)
          schedule += "at " + std::to_string(times() % 20) + "." + std::to_string(times() % 10) + " s set i" +
                      std::to_string(k + 1) + (j % 2 ? " false\n" : " true\n");
    ASSERT_TRUE(runsSatisfy(script + schedule, worst, runOut, recurring)) << runOut;
  }
  for (const auto& [why, k] : notes) std::printf("  no counter-run (%zu): %s\n", k, why.c_str());
  std::printf("  counter-runs: %zu violated of %zu refused\n", counters, unrealizable);
  std::printf("several G (q -> G s): %u worlds, %zu realizable (%zu in phases, %zu with an input), %zu unrealizable\n",
              count, realizable, phased, withInput, unrealizable);
  EXPECT_GE(realizable, count / 20);
  EXPECT_GE(unrealizable, count / 10);
  EXPECT_GE(phased, count / 200);
  EXPECT_GE(counters, unrealizable * 9 / 10);
}

// ---- Next-step responses with inputs ---------------------------------------

// The game of G (t1 -> X s1) & G (t2 -> X s2) over two inputs a, b: at each
// step the environment picks the inputs, the robot sees them and picks an
// action, which must put it into the answer of every response due.
struct InputGame {
  const BruteGame& b;
  Cells q;                          // the region Q a trigger may read
  int form[2] = {0, 0};             // each trigger's form (text below)
  Cells answer[2];
  static constexpr const char* kForms[] = {"a", "b", "a & Q", "!a", "a | b", "b & !Q"};
  bool due(int r, uint32_t c, unsigned v) const {
    const bool a = v & 1, bb = v & 2;
    switch (form[r]) {
      case 0: return a;
      case 1: return bb;
      case 2: return a && q[c];
      case 3: return !a;
      case 4: return a || bb;
      default: return bb && !q[c];
    }
  }
  Cells cpre(const Cells& x) const {
    Cells out(b.size(), false);
    for (uint32_t c = 0; c < b.size(); ++c) {
      if (!b.isFree(c)) continue;
      bool every = true;
      for (unsigned v = 0; v < 4 && every; ++v) {
        bool some = false;
        for (const auto& act : b.actions(c)) {
          bool ok = true;
          for (uint32_t n : act)
            ok = ok && x[n] && (!due(0, c, v) || answer[0][n]) && (!due(1, c, v) || answer[1][n]);
          some = some || ok;
        }
        every = some;
      }
      out[c] = every;
    }
    return out;
  }
  // νX. safe ∩ CPre(X): where every response can be answered for ever.
  Cells safety(const Cells& safe) const {
    Cells x(b.size());
    for (uint32_t c = 0; c < b.size(); ++c) x[c] = safe[c] && b.isFree(c);
    for (;;) {
      const Cells p = cpre(x);
      Cells next(b.size());
      for (uint32_t c = 0; c < b.size(); ++c) next[c] = x[c] && p[c];
      if (next == x) return x;
      x = std::move(next);
    }
  }
  Cells buchi(const Cells& safe, const std::vector<Cells>& targets) const {
    Cells within(b.size());
    for (uint32_t c = 0; c < b.size(); ++c) within[c] = safe[c] && b.isFree(c);
    return generalizedBuchi(within, targets, [&](const Cells& x) { return cpre(x); }, safety(safe));
  }
};

// Random worlds with the scene's G !Z & G F P1 & ... and two next-step
// responses over two inputs (triggers that may or may not hold together,
// answers a region or its complement): btsynth's safe set equals the
// input game's safety, its verdict the input game's Büchi verdict, and
// every realizable mission is won against the worst slides and a seeded
// input schedule, as the checker confirms. (Solving the responses one
// after the other, or one move for every answer at once, failed here.)
TEST(ExactGame, NextResponsesMatchTheInputGame) {
  size_t realizable = 0, unrealizable = 0, together = 0, safeSets = 0, counters = 0, lassos = 0, responseBroken = 0;
  std::map<std::string, size_t> notes;   // why no counter-run was made
  const uint32_t count = worldCount() / 2;
  for (uint32_t seed = 1; seed <= count; ++seed) {
    Scene s = randomScene(seed + 3000000);
    std::mt19937 rng(seed);
    const uint32_t n = uint32_t(s.rows * s.cols);
    auto cells = [&](unsigned most) {
      std::vector<uint32_t> v;
      for (unsigned k = 1 + rng() % most; k-- > 0;) v.push_back(uint32_t(rng() % n));
      return v;
    };
    const auto at = s.declarations.find("robot R at");
    std::string extra = "input a\ninput b\n";
    auto region = [&](const std::string& name, const std::vector<uint32_t>& v) {
      extra += "region " + name + " =";
      for (uint32_t c : v) extra += " " + cellText(s.cols, c);
      extra += "\n";
    };
    const std::vector<uint32_t> q = cells(4), a1 = cells(5), a2 = cells(5);
    region("Q", q);
    region("A1", a1);
    region("A2", a2);
    const std::string decl = s.declarations.substr(0, at) + extra + s.declarations.substr(at);
    int form[2];
    bool negated[2];
    std::string mission = s.mission;
    for (int r = 0; r < 2; ++r) {
      form[r] = int(rng() % 6);
      negated[r] = rng() % 3 != 0;
      mission += std::string(" & G (") + InputGame::kForms[form[r]] + " -> X " + (negated[r] ? "!" : "") + "A" +
                 std::to_string(r + 1) + ")";
    }
    const std::string script = decl + "mission m: " + mission + "\n";
    SCOPED_TRACE("seed " + std::to_string(seed) + "\n" + script);
    Declared d(script);
    ASSERT_TRUE(d.ok) << d.output();
    const MissionRecord* m = d.state.mission("m");
    ASSERT_NE(m, nullptr);
    BruteGame real(*d.state.world());
    InputGame game{real, Cells(n, false), {form[0], form[1]}, {}};
    for (uint32_t c : q) game.q[c] = true;
    for (int r = 0; r < 2; ++r) {
      game.answer[r] = Cells(n, negated[r]);
      for (uint32_t c : r == 0 ? a1 : a2) game.answer[r][c] = !negated[r];
    }
    Cells safe(n, true);
    for (const auto& z : s.zones)
      for (uint32_t c : z) safe[c] = false;
    std::vector<Cells> targets;
    for (const auto& p : s.targets) {
      Cells t(n, false);
      for (uint32_t c : p) t[c] = true;
      targets.push_back(std::move(t));
    }
    bool both = false;
    for (uint32_t c = 0; c < n; ++c)
      for (unsigned v = 0; v < 4; ++v) both = both || (game.due(0, c, v) && game.due(1, c, v));
    together += both;
    const Cells win = game.buchi(safe, targets);
    if (!m->winning.undecided && m->winning.safe.size() == n) {
      Cells got(n, false);
      m->winning.safe.forEach([&](CellIndex c) { got[c] = true; });
      ASSERT_EQ(got, game.safety(safe)) << d.output();
      ++safeSets;
    }
    ASSERT_EQ(m->winning.realizable, bool(win[s.start])) << d.output();
    if (!win[s.start]) {
      ++unrealizable;
      // The environment's answer, inputs and slides, replays as a run the
      // checker finds violated, with every grid rule (and the lasso) kept.
      std::string why;
      auto lines = d.state.counterTrace(*m, why);
      if (!lines) {
        // Only a mission with no step to play (the robot starts where its
        // goals hold) goes without one.
        ASSERT_TRUE(m->synth.plan.steps.empty()) << why << "\n" << d.output();
        notes[why] += 1;
        continue;
      }
      expectViolated(*lines, d.output());
      if (HasFatalFailure()) return;
      ++counters;
      lassos += m->winning.counter->loopFrom.has_value();
      responseBroken += m->winning.counter->breaksResponse;
      continue;
    }
    ++realizable;
    // The inputs flip at seeded times; the slides are the worst.
    std::string schedule;
    std::mt19937 times(seed * 7 + 1);
    for (int k = 0; k < 12; ++k)
      schedule += "at " + std::to_string(1 + times() % 60) + "." + std::to_string(times() % 10) + " s set " +
                  (times() % 2 ? "a" : "b") + (times() % 2 ? " true\n" : " false\n");
    std::string runOut;
    SessionOptions worst;
    worst.worstSlides = true;
    ASSERT_TRUE(runsSatisfy(script + schedule, worst, runOut)) << runOut;
  }
  EXPECT_GE(realizable, count / 20);
  EXPECT_GE(unrealizable, count / 10);
  EXPECT_GE(together, count / 4);
  EXPECT_GE(safeSets, count / 2);
  for (const auto& [why, k] : notes) std::printf("  no counter-run (%zu): %s\n", k, why.c_str());
  EXPECT_GE(counters, unrealizable * 99 / 100);
  std::printf("  counter-runs: %zu violated (%zu lassos, %zu break a due response)\n", counters, lassos, responseBroken);
  std::printf("next-step responses: %u worlds, %zu realizable, %zu unrealizable, %zu with triggers that may come "
              "together, %zu safe sets compared\n",
              count, realizable, unrealizable, together, safeSets);
}

// ---- Reactions against their game ------------------------------------------

// The game of G !Z & G F P_1 & ... & G (alarm -> F B), explicit: a state is
// (c, pending); at each step the environment sets the alarm (the robot sees
// it), the robot moves, the slides choose; the alarm is answered where the
// robot is in B. Won: the G F targets and "nothing pending" each infinitely
// often. The robot here answers only at cells (an alarm raised while it
// leaves B is pending in this game, answered by the checker), so a game won
// here is won by the mission.
struct ReactionGame {
  const BruteGame& b;
  Cells good, answer;
  std::vector<Cells> targets;
  uint32_t states() const { return uint32_t(b.size()) * 2; }
  Cells cpre(const Cells& x) const {
    Cells out(states(), false);
    for (uint32_t st = 0; st < states(); ++st) {
      const uint32_t c = st / 2, p = st % 2;
      if (!b.isFree(c) || !good[c]) continue;
      bool every = true;
      for (uint32_t a = 0; a < 2 && every; ++a) {
        const uint32_t p1 = (p || a) && !answer[c];
        bool some = false;
        for (const auto& act : b.actions(c)) {
          bool all = true;
          for (uint32_t n : act) all = all && x[n * 2 + (p1 && !answer[n])];
          if (all) { some = true; break; }
        }
        every = some;
      }
      out[st] = every;
    }
    return out;
  }
  bool wins(uint32_t start) const {
    std::vector<Cells> sets;
    for (const Cells& t : targets) {
      Cells f(states(), false);
      for (uint32_t st = 0; st < states(); ++st) f[st] = t[st / 2];
      sets.push_back(std::move(f));
    }
    Cells idle(states(), false);
    for (uint32_t st = 0; st < states(); ++st) idle[st] = st % 2 == 0;
    sets.push_back(std::move(idle));
    Cells within(states());
    for (uint32_t st = 0; st < states(); ++st) within[st] = b.isFree(st / 2) && good[st / 2];
    return generalizedBuchi(within, sets, [&](const Cells& x) { return cpre(x); }, within)[start * 2];
  }
};

// Random worlds with the scene's mission and G (alarm -> F B): where the
// reaction game is won, btsynth must not call the mission unrealizable;
// every realizable one keeps visiting its targets under a pulsed alarm.
TEST(ExactGame, ReactionsAreRefusedOnlyWhereTheirGameIsLost) {
  size_t won = 0, realizable = 0, refusedWon = 0, undecidedWon = 0, lost = 0, pulsedRuns = 0, pulsedOnce = 0;
  const uint32_t count = worldCount() / 2;
  for (uint32_t seed = 1; seed <= count; ++seed) {
    Scene s = randomScene(seed + 7000000);
    std::mt19937 rng(seed * 3 + 1);
    const uint32_t n = uint32_t(s.rows * s.cols);
    const auto at = s.declarations.find("robot R at");
    std::vector<uint32_t> bs;
    std::string extra = "input alarm\nregion B =";
    for (unsigned k = 1 + rng() % 2; k-- > 0;) {
      bs.push_back(uint32_t(rng() % n));
      extra += " " + cellText(s.cols, bs.back());
    }
    extra += "\n";
    const std::string script = s.declarations.substr(0, at) + extra + s.declarations.substr(at) + "mission m: " +
                               s.mission + " & G (alarm -> F B)\n";
    SCOPED_TRACE("seed " + std::to_string(seed) + "\n" + script);
    Declared d(script);
    ASSERT_TRUE(d.ok) << d.output();
    const MissionRecord* m = d.state.mission("m");
    ASSERT_NE(m, nullptr);
    if (!m->synth.error.empty()) continue;
    BruteGame b(*d.state.world());
    ReactionGame game{b, Cells(n, true), Cells(n, false), {}};
    for (const auto& z : s.zones)
      for (uint32_t c : z) game.good[c] = false;
    for (uint32_t c : bs) game.answer[c] = true;
    for (const auto& p : s.targets) {
      game.targets.emplace_back(n, false);
      for (uint32_t c : p) game.targets.back()[c] = true;
    }
    const bool wins = game.wins(s.start);
    won += wins;
    lost += !wins;
    realizable += m->winning.realizable;
    if (m->winning.realizable) {
      // The alarm pulsed every 1.7 to 3.2 s for 240 s, under the worst
      // slides: every G F target is still visited in the second half (the
      // tree answered at once every time, and a pulse that came back
      // before the interrupted leg ended starved it; found in review).
      std::string pulses;
      const unsigned period = 17 + seed % 16;   // tenths of a second
      for (unsigned t = 10; t < 2400; t += period)
        pulses += "at " + std::to_string(t / 10) + "." + std::to_string(t % 10) + " s set alarm true\nat " +
                  std::to_string((t + 1) / 10) + "." + std::to_string((t + 1) % 10) + " s set alarm false\n";
      SessionOptions worst;
      worst.worstSlides = true;
      auto r = runSession(script + pulses + "run 240 s\ncheck m\n", worst);
      ASSERT_EQ(r.status, RunStatus::Ok) << r.err << r.out;
      size_t targetsSeen = 0;
      for (const auto& l : r.lines()) {
        ASSERT_EQ(l.rfind("  FAIL", 0), std::string::npos) << r.out;
        static const std::regex last(R"(^  ok   GF P\d+: witnessed .*last at t=([0-9.]+)\))");
        std::smatch mt;
        if (std::regex_search(l, mt, last)) {
          EXPECT_GE(std::stod(mt[1]), 120.0) << l << "\n" << script << pulses;
          ++targetsSeen;
        }
      }
      EXPECT_EQ(targetsSeen, s.targets.size()) << r.out;
      ++pulsedRuns;
      // The same targets as F goals under the same alarm: the mission is
      // done, every goal witnessed and every alarm answered (the tree
      // answered at once and an alarm pulsed faster than a leg kept its
      // goal open for ever).
      std::string once = script;
      for (size_t k; (k = once.find("GF P")) != std::string::npos;) once.replace(k, 2, "F");
      auto f = runSession(once + pulses + "run 240 s\ncheck m\n", worst);
      ASSERT_EQ(f.status, RunStatus::Ok) << f.err << f.out;
      if (f.out.find("realizable from") != std::string::npos) {
        EXPECT_NE(f.out.find(", done)"), std::string::npos) << once << pulses << f.out;
        EXPECT_EQ(f.out.find("open"), std::string::npos) << once << pulses << f.out;
        ++pulsedOnce;
      }
    }
    if (wins && !m->winning.realizable) {
      if (m->winning.undecided) ++undecidedWon;
      else {
        ++refusedWon;
        if (std::getenv("BTSYNTH_SHOW_REFUSED")) std::printf("=====\n%s%s", script.c_str(), d.output().c_str());
      }
    }
  }
  std::printf("reactions against their game: %u worlds, %zu won by the game (%zu lost), %zu realizable; of the won, "
              "%zu refused, %zu undecided; %zu realizable run with a pulsed alarm, every target still visited; "
              "%zu as F goals, each done\n",
              count, won, lost, realizable, refusedWon, undecidedWon, pulsedRuns, pulsedOnce);
  EXPECT_EQ(refusedWon, 0u);
}

// ---- The order of F goals -------------------------------------------------

// The game of the goals visited, explicit: a state is (c, the goals visited
// V); arriving at a cell visits its goals; the mission is won once every
// goal is visited, the robot having stayed where the G conjuncts hold.
struct VisitGame {
  const BruteGame& b;
  Cells good;
  std::vector<Cells> goals;
  uint32_t at(uint32_t c) const {
    uint32_t m = 0;
    for (size_t i = 0; i < goals.size(); ++i)
      if (goals[i][c]) m |= uint32_t(1) << i;
    return m;
  }
  bool wins(uint32_t start) const {
    const uint32_t full = (uint32_t(1) << goals.size()) - 1, n = uint32_t(b.size());
    std::vector<Cells> won(full + 1, Cells(n, false));
    for (uint32_t c = 0; c < n; ++c) won[full][c] = good[c] && b.isFree(c);
    for (uint32_t V = full; V-- > 0;) {
      // The value of arriving at n with V visited.
      auto value = [&](uint32_t c) { return (at(c) & ~V) ? bool(won[V | at(c)][c]) : bool(won[V][c]); };
      for (bool grew = true; grew;) {
        grew = false;
        for (uint32_t c = 0; c < n; ++c) {
          if (won[V][c] || !good[c] || !b.isFree(c) || (at(c) & ~V)) continue;
          for (const auto& a : b.actions(c)) {
            bool all = true;
            for (uint32_t o : a) all = all && good[o] && value(o);
            if (all) { won[V][c] = true; grew = true; break; }
          }
        }
      }
    }
    return good[start] && won[at(start)][start];
  }
};

// Random worlds with G !Z & F P1 & F P2 (& F P3) (G (Q -> G !Y) makes
// the order matter in a third of them: it is not in the visit game, so
// there only the orders are tried): where the visit game is lost the
// mission is refused; where it is won, it is realizable (some order of its
// goals wins) or UNDECIDED (only an order chosen as the run goes wins),
// never refused; every realizable mission is won under the worst slides.
TEST(ExactGame, FGoalsInAnyOrderMatchTheVisitGame) {
  size_t realizable = 0, unrealizable = 0, undecided = 0, reordered = 0, persisted = 0, visitStarts = 0;
  const uint32_t count = worldCount();
  for (uint32_t seed = 1; seed <= count; ++seed) {
    Scene s = randomScene(seed + 6000000);
    std::mt19937 rng(seed * 13 + 7);
    const uint32_t n = uint32_t(s.rows * s.cols);
    const size_t k = std::min<size_t>(s.targets.size(), 2 + rng() % 2);
    std::string mission;
    for (size_t z = 0; z < s.zones.size(); ++z) mission += "G !Z" + std::to_string(z + 1) + " & ";
    std::vector<std::string> fs;
    for (size_t t = 0; t < k; ++t) fs.push_back("F P" + std::to_string(t + 1));
    std::shuffle(fs.begin(), fs.end(), rng);
    for (size_t t = 0; t < k; ++t) mission += (t ? " & " : "") + fs[t];
    const bool persist = rng() % 3 == 0;
    std::string decl = s.declarations;
    if (persist) {
      // Once P1 is visited, Y is out of bounds.
      const auto at = decl.find("robot R at");
      decl = decl.substr(0, at) + "region Y = " + cellText(s.cols, uint32_t(rng() % n)) + " " +
             cellText(s.cols, uint32_t(rng() % n)) + "\n" + decl.substr(at);
      mission += " & G (P1 -> G !Y)";
    }
    const std::string script = decl + "mission m: " + mission + "\n";
    SCOPED_TRACE("seed " + std::to_string(seed) + "\n" + script);
    Declared d(script);
    ASSERT_TRUE(d.ok) << d.output();
    const MissionRecord* m = d.state.mission("m");
    ASSERT_NE(m, nullptr);
    if (!m->synth.error.empty()) continue;
    if (!persist) {
      BruteGame b(*d.state.world());
      VisitGame game{b, Cells(n, true), {}};
      for (const auto& z : s.zones)
        for (uint32_t c : z) game.good[c] = false;
      for (size_t t = 0; t < k; ++t) {
        game.goals.emplace_back(n, false);
        for (uint32_t c : s.targets[t]) game.goals.back()[c] = true;
      }
      const bool wins = game.wins(s.start);
      // The word-parallel visit game (winning/VisitGame.h) from every start.
      VisitGameRequest req;
      req.game = d.state.game();
      req.good = CellBits(n);
      for (uint32_t c = 0; c < n; ++c)
        if (game.good[c] && b.isFree(c)) req.good.set(c);
      for (const Cells& goal : game.goals) {
        req.goals.emplace_back(n);
        for (uint32_t c = 0; c < n; ++c)
          if (goal[c]) req.goals.back().set(c);
      }
      for (uint32_t c = 0; c < n; ++c) {
        if (!b.isFree(c)) continue;
        req.start = CellSet::single(c);
        ASSERT_EQ(solveVisitGame(req).wins, game.wins(c)) << "from " << cellText(s.cols, c) << "\n" << d.output();
        ++visitStarts;
      }
      if (!wins) {
        ASSERT_TRUE(!m->winning.realizable && !m->winning.undecided) << d.output();
      } else {
        ASSERT_TRUE(m->winning.realizable || m->winning.undecided) << d.output();
      }
      if (m->winning.undecided) {
        EXPECT_NE(m->winning.reason.find("chooses the next F goal as the run goes wins"), std::string::npos) << d.output();
      }
    } else {
      persisted += 1;
    }
    if (m->winning.undecided) {
      ++undecided;
      continue;
    }
    if (!m->winning.realizable) {
      ++unrealizable;
      continue;
    }
    ++realizable;
    // Planned in another order than the written one.
    std::string written;
    for (const auto& item : m->spec.items)
      if (item.kind == lang::ConjunctKind::Reach) written += item.text + ",";
    std::string asWritten;
    for (const auto& f : fs) asWritten += f + ",";
    reordered += written != asWritten;
    std::string runOut;
    SessionOptions worst;
    worst.worstSlides = true;
    ASSERT_TRUE(runsSatisfy(script, worst, runOut, false)) << runOut;
  }
  std::printf("F goals in any order: %u worlds (%zu with G (P1 -> G !Y)), %zu realizable (%zu in another order "
              "than written), %zu unrealizable, %zu undecided; the visit game compared from %zu starts\n",
              count, persisted, realizable, reordered, unrealizable, undecided, visitStarts);
  EXPECT_GE(realizable, count / 10);
  EXPECT_GE(unrealizable, count / 20);
  EXPECT_GE(reordered, count / 200);
}

// The input game with a bit per G (Q_k -> G !Y_k), or G (Q_k & i_k ->
// G !Y_k) where input[k] (i_k an input of its own): a state is c * 2^K +
// bits, the bits gain those whose Q holds where the robot arrives (for an
// input, those the environment raises there, at rest, where the robot sees
// it, or while the robot is on its way from or to a Q_k cell, where it does
// not: MaskGame), and Y_k is unsafe once bit k is set.
struct PhasedInputGame : PhaseBits {
  const InputGame& in;
  uint32_t states() const { return uint32_t(in.b.size()) * width(); }
  bool safe(const Cells& base, uint32_t st) const {
    const uint32_t c = st / width(), bits = st % width();
    return base[c] && in.b.isFree(c) && keepsY(c, bits);
  }
  Cells cpre(const Cells& x) const {
    Cells out(states(), false);
    for (uint32_t st = 0; st < states(); ++st) {
      const uint32_t c = st / width(), bits = st % width();
      if (!in.b.isFree(c)) continue;
      const uint32_t w = width();
      if (!PhaseBits::everyRaise(bits, raisable(c) & ~bits, [&](uint32_t v) { return v == bits || x[c * w + v]; }))
        continue;
      bool every = true;
      for (unsigned v = 0; v < 4 && every; ++v) {
        bool some = false;
        for (const auto& act : in.b.actions(c)) {
          bool ok = true;
          for (uint32_t n : act)
            ok = ok &&
                 PhaseBits::everyRaise(bits | forced(n), (raisable(c) | raisable(n)) & ~bits,
                                      [&](uint32_t r) { return bool(x[n * w + r]); }) &&
                 (!in.due(0, c, v) || in.answer[0][n]) && (!in.due(1, c, v) || in.answer[1][n]);
          some = some || ok;
        }
        every = some;
      }
      out[st] = every;
    }
    return out;
  }
  Cells buchi(const Cells& base, const std::vector<Cells>& targets) const {
    Cells within(states());
    for (uint32_t st = 0; st < states(); ++st) within[st] = safe(base, st);
    return generalizedBuchi(within, overStates(targets, states()), [&](const Cells& x) { return cpre(x); }, within);
  }
};

// Random worlds with the scene's G !Z & G F P1 & ..., two next-step
// responses over two inputs and one or two G (Q_k -> G !Y_k), a third of
// the q reading an input of its own (Q_k & i_k): btsynth's
// verdict (the responses' demands limiting the moves of every phase) equals
// the phased input game's, every realizable mission is won against the
// worst slides and a seeded input schedule, and refusals replay as
// violated runs.
TEST(ExactGame, PersistWithResponsesMatchesThePhasedInputGame) {
  size_t realizable = 0, unrealizable = 0, phased = 0, counters = 0, withInput = 0, phasedWithInput = 0, undecided = 0;
  std::map<std::string, size_t> notes;
  const uint32_t count = worldCount() / 2;
  for (uint32_t seed = 1; seed <= count; ++seed) {
    Scene s = randomScene(seed + 4000000);
    std::mt19937 rng(seed * 5 + 3);
    const uint32_t n = uint32_t(s.rows * s.cols);
    auto cells = [&](unsigned most) {
      std::vector<uint32_t> v;
      for (unsigned k = 1 + rng() % most; k-- > 0;) v.push_back(uint32_t(rng() % n));
      return v;
    };
    const auto at = s.declarations.find("robot R at");
    std::string extra = "input a\ninput b\n";
    auto region = [&](const std::string& name, const std::vector<uint32_t>& v) {
      extra += "region " + name + " =";
      for (uint32_t c : v) extra += " " + cellText(s.cols, c);
      extra += "\n";
    };
    const std::vector<uint32_t> q = cells(4), a1 = cells(5), a2 = cells(5);
    region("Q", q);
    region("A1", a1);
    region("A2", a2);
    const size_t persists = 1 + rng() % 2;
    std::vector<std::vector<uint32_t>> pq, py;
    std::vector<bool> inputs;
    std::string mission = s.mission;
    for (size_t k = 0; k < persists; ++k) {
      const std::string K = std::to_string(k + 1);
      pq.push_back(cells(3));
      py.push_back(cells(4));
      inputs.push_back(rng() % 3 == 0);
      region("PQ" + K, pq.back());
      region("PY" + K, py.back());
      if (inputs.back()) extra += "input i" + K + "\n";
      mission += " & G (PQ" + K + (inputs.back() ? " & i" + K : "") + " -> G !PY" + K + ")";
    }
    const std::string decl = s.declarations.substr(0, at) + extra + s.declarations.substr(at);
    int form[2];
    bool negated[2];
    for (int r = 0; r < 2; ++r) {
      form[r] = int(rng() % 6);
      negated[r] = rng() % 3 != 0;
      mission += std::string(" & G (") + InputGame::kForms[form[r]] + " -> X " + (negated[r] ? "!" : "") + "A" +
                 std::to_string(r + 1) + ")";
    }
    const std::string script = decl + "mission m: " + mission + "\n";
    SCOPED_TRACE("seed " + std::to_string(seed) + "\n" + script);
    Declared d(script);
    ASSERT_TRUE(d.ok) << d.output();
    const MissionRecord* m = d.state.mission("m");
    ASSERT_NE(m, nullptr);
    BruteGame real(*d.state.world());
    InputGame game{real, Cells(n, false), {form[0], form[1]}, {}};
    for (uint32_t c : q) game.q[c] = true;
    for (int r = 0; r < 2; ++r) {
      game.answer[r] = Cells(n, negated[r]);
      for (uint32_t c : r == 0 ? a1 : a2) game.answer[r][c] = !negated[r];
    }
    PhasedInputGame phasedGame{{{}, {}, inputs}, game};
    for (size_t k = 0; k < persists; ++k) {
      phasedGame.q.emplace_back(n, false);
      phasedGame.y.emplace_back(n, false);
      for (uint32_t c : pq[k]) phasedGame.q[k][c] = true;
      for (uint32_t c : py[k]) phasedGame.y[k][c] = true;
    }
    Cells safe(n, true);
    for (const auto& z : s.zones)
      for (uint32_t c : z) safe[c] = false;
    std::vector<Cells> targets;
    for (const auto& p : s.targets) {
      Cells t(n, false);
      for (uint32_t c : p) t[c] = true;
      targets.push_back(std::move(t));
    }
    const bool expect = phasedGame.buchi(safe, targets)[phasedGame.start(s.start)];
    if (m->winning.undecided) {
      // Guards of held places are not walked in the phases: kept as G s,
      // refused so and realizable without them (found in review).
      ASSERT_FALSE(m->synth.plan.standby.empty()) << d.output();
      ASSERT_NE(d.output().find("guarded by"), std::string::npos) << d.output();
      ++undecided;
      continue;
    }
    ASSERT_EQ(m->winning.realizable, expect) << d.output();
    if (!expect) {
      ++unrealizable;
      std::string why;
      auto lines = d.state.counterTrace(*m, why);
      if (!lines) {
        noteMissing(notes, why, script, d.output());
        continue;
      }
      expectViolated(*lines, d.output());
      if (HasFatalFailure()) return;
      ++counters;
      continue;
    }
    ++realizable;
    phased += !m->winning.laterPhases.empty();
    const bool anyInput = std::find(inputs.begin(), inputs.end(), true) != inputs.end();
    withInput += anyInput;
    phasedWithInput += anyInput && !m->winning.laterPhases.empty();
    std::string schedule;
    std::mt19937 times(seed * 7 + 1);
    for (int k = 0; k < 12; ++k)
      schedule += "at " + std::to_string(1 + times() % 60) + "." + std::to_string(times() % 10) + " s set " +
                  (times() % 2 ? "a" : "b") + (times() % 2 ? " true\n" : " false\n");
    // Each q's input rises at seeded times, mid-move as likely as not.
    for (size_t k = 0; k < persists; ++k)
      if (inputs[k])
        for (int j = 0; j < 2; ++j)
          schedule += "at " + std::to_string(times() % 20) + "." + std::to_string(times() % 10) + " s set i" +
                      std::to_string(k + 1) + (j % 2 ? " false\n" : " true\n");
    std::string runOut;
    SessionOptions worst;
    worst.worstSlides = true;
    ASSERT_TRUE(runsSatisfy(script + schedule, worst, runOut)) << runOut;
  }
  for (const auto& [why, k] : notes) std::printf("  no counter-run (%zu): %s\n", k, why.c_str());
  std::printf("  counter-runs: %zu violated of %zu refused\n", counters, unrealizable);
  std::printf("G (q -> G s) with next-step responses: %u worlds, %zu realizable (%zu in phases; %zu with a q that "
              "reads an input, %zu of them in phases), %zu unrealizable, %zu undecided\n",
              count, realizable, phased, withInput, phasedWithInput, unrealizable, undecided);
  EXPECT_GE(realizable, count / 40);   // responses over two inputs refuse most (5.7 % won in the long mode)
  EXPECT_GE(unrealizable, count / 10);
  EXPECT_GE(phased, count / 200);
  EXPECT_GE(counters, unrealizable * 9 / 10);
}

// Random worlds with the scene's mission and a reaction G (alarm -> F B):
// every refused mission has a counter-run (the environment raises the
// alarm where the answer or the leg it interrupts is lost, steering the
// robot there by its slides) that the checker finds violated, grid rules
// and lasso kept; every realizable one is won under the worst slides with
// the alarm raised at seeded times.
TEST(ExactGame, ReactionCounterRunsAreViolated) {
  size_t realizable = 0, unrealizable = 0, counters = 0, raisedRuns = 0, withResponse = 0;
  std::map<std::string, size_t> notes;
  const uint32_t count = worldCount() / 2;
  for (uint32_t seed = 1; seed <= count; ++seed) {
    Scene s = randomScene(seed + 4000000);
    std::mt19937 rng(seed);
    const uint32_t n = uint32_t(s.rows * s.cols);
    const auto at = s.declarations.find("robot R at");
    std::string extra = "input alarm\nregion B =";
    for (unsigned k = 1 + rng() % 2; k-- > 0;) extra += " " + cellText(s.cols, uint32_t(rng() % n));
    extra += "\n";
    // A third of the missions also have a next-step response over another
    // input and the alarm.
    const bool response = rng() % 3 == 0;
    if (response) extra += "input siren\n";
    const std::string decl = s.declarations.substr(0, at) + extra + s.declarations.substr(at);
    const std::string script = decl + "mission m: " + s.mission + " & G (alarm -> F B)" +
                               (response ? " & G (siren | alarm -> X !Z1)" : "") + "\n";
    withResponse += response;
    SCOPED_TRACE("seed " + std::to_string(seed) + "\n" + script);
    Declared d(script);
    ASSERT_TRUE(d.ok) << d.output();
    const MissionRecord* m = d.state.mission("m");
    ASSERT_NE(m, nullptr);
    if (!m->synth.error.empty()) continue;
    if (m->winning.realizable) {
      ++realizable;
      std::string schedule;
      std::mt19937 times(seed * 5 + 3);
      for (int k = 0; k < 6; ++k)
        schedule += "at " + std::to_string(1 + times() % 40) + "." + std::to_string(times() % 10) + " s set alarm " +
                    (k % 2 ? "false\n" : "true\n");
      std::string runOut;
      SessionOptions worst;
      worst.worstSlides = true;
      ASSERT_TRUE(runsSatisfy(script + schedule, worst, runOut)) << runOut;
      continue;
    }
    ++unrealizable;
    std::string why;
    auto lines = d.state.counterTrace(*m, why);
    if (!lines) {
      noteMissing(notes, why, script, d.output());
      continue;
    }
    std::string text;
    expectViolated(*lines, d.output(), &text);
    if (HasFatalFailure()) return;
    ++counters;
    const bool raises = text.find("\"ev\":\"input\",\"name\":\"alarm\",\"value\":true") != std::string::npos;
    raisedRuns += raises;
    if (raises && std::getenv("BTSYNTH_SHOW_RAISE")) std::printf("%s", script.c_str());
  }
  for (const auto& [why, k] : notes) std::printf("  no counter-run (%zu): %s\n", k, why.c_str());
  std::printf("reactions: %u worlds (%zu with a next-step response too), %zu realizable, %zu unrealizable (%zu "
              "counter-runs violated, %zu raise the alarm)\n",
              count, withResponse, realizable, unrealizable, counters, raisedRuns);
  EXPECT_GE(realizable, count / 20);
  EXPECT_GE(raisedRuns, count / 50);
  EXPECT_GE(counters, unrealizable * 95 / 100);
}

// Random worlds with the scene's mission, a reaction G (alarm -> F B) and
// one or two G (PQ_k -> G !PY_k) (a third with a next-step response too):
// G (q -> G s) is kept as G s there (sound), every realizable mission is
// won under the worst slides with the alarm raised at seeded times, as the
// checker confirms; refused so but realizable without the G (q -> G s),
// it reads UNDECIDED and is not run; the refusals' counter-runs that are
// made (those of the mission without them) replay violated.
TEST(ExactGame, PersistWithReactionsIsWonWhereverRealizable) {
  size_t realizable = 0, unrealizable = 0, undecided = 0, phased = 0, counters = 0;
  std::map<std::string, size_t> notes;
  const uint32_t count = worldCount() / 2;
  for (uint32_t seed = 1; seed <= count; ++seed) {
    Scene s = randomScene(seed + 5000000);
    std::mt19937 rng(seed * 11 + 5);
    const uint32_t n = uint32_t(s.rows * s.cols);
    auto cells = [&](unsigned most) {
      std::string out;
      for (unsigned k = 1 + rng() % most; k-- > 0;) out += " " + cellText(s.cols, uint32_t(rng() % n));
      return out;
    };
    const auto at = s.declarations.find("robot R at");
    std::string extra = "input alarm\nregion B =" + cells(2) + "\n";
    std::string mission = s.mission + " & G (alarm -> F B)";
    for (size_t k = 0, K = 1 + rng() % 2; k < K; ++k) {
      const std::string id = std::to_string(k + 1);
      extra += "region PQ" + id + " =" + cells(3) + "\nregion PY" + id + " =" + cells(3) + "\n";
      mission += " & G (PQ" + id + " -> G !PY" + id + ")";
    }
    if (rng() % 3 == 0) {
      extra += "input siren\n";
      mission += " & G (siren -> X !Z1)";
    }
    const std::string script = s.declarations.substr(0, at) + extra + s.declarations.substr(at) + "mission m: " +
                               mission + "\n";
    SCOPED_TRACE("seed " + std::to_string(seed) + "\n" + script);
    Declared d(script);
    ASSERT_TRUE(d.ok) << d.output();
    const MissionRecord* m = d.state.mission("m");
    ASSERT_NE(m, nullptr);
    if (!m->synth.error.empty()) continue;
    if (m->winning.undecided) {
      // Refused as G s, realizable without the G (q -> G s), or refused
      // as the tree answers, realizable without the reaction: neither
      // verdict is claimed, and the mission is not run.
      EXPECT_TRUE(d.output().find("UNDECIDED: with G (PQ") != std::string::npos ||
                  d.output().find("UNDECIDED: refused with G (alarm -> F B)") != std::string::npos)
          << d.output();
      EXPECT_NE(d.output().find("not queued"), std::string::npos) << d.output();
      ++undecided;
      continue;
    }
    if (m->winning.realizable) {
      ++realizable;
      phased += !m->winning.laterPhases.empty();
      std::string schedule;
      std::mt19937 times(seed * 5 + 3);
      for (int k = 0; k < 6; ++k)
        schedule += "at " + std::to_string(1 + times() % 40) + "." + std::to_string(times() % 10) + " s set " +
                    (times() % 3 ? "alarm " : "siren ") + (k % 2 ? "false\n" : "true\n");
      if (schedule.find("siren") != std::string::npos && script.find("input siren") == std::string::npos) {
        std::string kept;
        std::istringstream lines(schedule);
        for (std::string line; std::getline(lines, line);)
          if (line.find("siren") == std::string::npos) kept += line + "\n";
        schedule = kept;
      }
      std::string runOut;
      SessionOptions worst;
      worst.worstSlides = true;
      ASSERT_TRUE(runsSatisfy(script + schedule, worst, runOut)) << runOut;
      continue;
    }
    ++unrealizable;
    std::string why;
    auto lines = d.state.counterTrace(*m, why);
    if (!lines) {
      noteMissing(notes, why, script, d.output());
      continue;
    }
    expectViolated(*lines, d.output());
    if (HasFatalFailure()) return;
    ++counters;
  }
  for (const auto& [why, k] : notes) std::printf("  no counter-run (%zu): %s\n", k, why.c_str());
  std::printf("G (q -> G s) with a reaction: %u worlds, %zu realizable (%zu in phases), %zu unrealizable (%zu "
              "counter-runs violated), %zu undecided\n",
              count, realizable, phased, unrealizable, counters, undecided);
  EXPECT_GE(realizable, count / 40);
  // With a reaction, G (q -> G s) is G s from the start (getWinningRegion:
  // solved in phases, a reaction's actions and the guards its detour sets
  // going were not walked in every phase, and a review found runs that
  // failed), and such refusals get no counter-run: the few made (another
  // conjunct fails first) must replay violated.
  EXPECT_EQ(phased, 0u);
  EXPECT_GE(counters, unrealizable / 20);
}

// ---- The reasons' claims ---------------------------------------------------

// The cells the robot walks to from `s` inside `safe`, slides ignored.
Cells walkRegion(const BruteGame& b, const Cells& safe, uint32_t s) {
  Cells seen(b.size(), false);
  std::vector<uint32_t> work{s};
  seen[s] = true;
  while (!work.empty()) {
    const uint32_t c = work.back();
    work.pop_back();
    for (uint32_t n : b.successors(c))
      if (safe[n] && b.isFree(n) && !seen[n]) {
        seen[n] = true;
        work.push_back(n);
      }
  }
  return seen;
}

// For random worlds, zones and targets: every start cell outside the
// attractor is walled or sliding (never both); a walled one's region
// meets no target and every cut cell is free, outside the safe set and
// next to that region; a sliding one's region meets the target; every
// slide starts at ice outside the attractor and ends outside it.
TEST(ExactGame, EveryClaimOfACutIsTrue) {
  size_t walled = 0, sliding = 0, slides = 0;
  const uint32_t count = worldCount() * 2;
  for (uint32_t seed = 1; seed <= count; ++seed) {
    const Scene s = randomScene(seed + 1000000);
    Declared d(s.declarations);
    ASSERT_TRUE(d.ok) << d.output();
    const world::GridWorld& w = *d.state.world();
    const Game& g = *d.state.game();
    BruteGame b(w);
    Cells safe(b.size(), true), target(b.size(), false);
    for (const auto& z : s.zones)
      for (uint32_t c : z) safe[c] = false;
    for (uint32_t c : s.targets[0]) target[c] = true;
    CellBits within(b.size());
    for (uint32_t c = 0; c < b.size(); ++c)
      if (safe[c] && b.isFree(c)) within.set(c);
    const Attractor a = reachFixpoint(g, within, CellSet(s.targets[0]));
    const BruteGame::Reach u = b.reach(safe, target);
    std::vector<CellIndex> from;
    for (uint32_t c = 0; c < b.size(); ++c)
      if (within.test(c) && !u.cells[c]) from.push_back(c);
    if (from.empty()) continue;
    SCOPED_TRACE("seed " + std::to_string(seed) + "\n" + s.declarations);
    CutRequest request{&g, &within, &a, CellSet(from)};
    const CutResult cut = cutOf(request);
    ASSERT_EQ(cut.walled.size() + cut.sliding.size(), from.size());
    ASSERT_TRUE(cut.walled.intersect(cut.sliding).empty());
    Cells walledRegion(b.size(), false);
    for (CellIndex c : cut.walled) {
      const Cells region = walkRegion(b, safe, c);
      for (uint32_t x = 0; x < b.size(); ++x) {
        ASSERT_FALSE(region[x] && target[x]) << "walled from " << c << " but reaches " << x;
        walledRegion[x] = walledRegion[x] || region[x];
      }
      ++walled;
    }
    for (CellIndex x : cut.cut) {
      ASSERT_TRUE(b.isFree(x) && !safe[x]) << x;
      bool beside = false;
      for (uint32_t y = 0; y < b.size(); ++y)
        if (walledRegion[y])
          for (uint32_t n : b.successors(y)) beside = beside || n == x;
      // A move into x may be blocked while the cells touch: x is then next
      // to the region in the grid, which the successors do not show.
      if (!beside) {
        for (int d = 0; d < g.directions() && !beside; ++d)
          for (uint32_t y = 0; y < b.size() && !beside; ++y)
            if (walledRegion[y] && w.neighbour(y, world::Dir(d)) == std::optional<CellIndex>(x)) beside = true;
      }
      ASSERT_TRUE(beside) << x;
    }
    for (CellIndex c : cut.sliding) {
      const Cells region = walkRegion(b, safe, c);
      bool meets = false;
      for (uint32_t x = 0; x < b.size(); ++x) meets = meets || (region[x] && target[x]);
      ASSERT_TRUE(meets) << c;
      ++sliding;
    }
    if (!cut.sliding.empty()) {
      ASSERT_FALSE(cut.slides.empty());
    }
    for (const Slide& sl : cut.slides) {
      ASSERT_TRUE(w.isSlippery(sl.from)) << sl.from;
      ASSERT_FALSE(u.cells[sl.from]) << sl.from;
      ASSERT_FALSE(u.cells[sl.to]) << sl.to;
      const auto& succ = b.successors(sl.from);
      ASSERT_NE(std::find(succ.begin(), succ.end(), sl.to), succ.end()) << sl.from << " to " << sl.to;
      ++slides;
    }
  }
  EXPECT_GE(walled, 50u);
  EXPECT_GE(sliding, 20u);
  EXPECT_GE(slides, 20u);
}

}  // namespace
}  // namespace btsynth::interp::test
