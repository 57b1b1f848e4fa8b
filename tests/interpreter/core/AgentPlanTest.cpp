// SPDX-License-Identifier: GPL-3.0-or-later
// The robot's strategy in the product game (issue 12: AgentPlan, the
// executor's, for a G F cycle alone) played against a chasing beast that moves every other step (FrozenLake+'s rules), the
// beast choosing among the moves its rule allows by a seeded draw: the
// robot never stands on a hole, never meets the beast (after either move),
// and visits every goal again and again. In the suite: random 10×10
// lakes; BTSYNTH_FROZENLAKE_RUNS=1: EffBT's 32×32 instance under 20 seeds,
// 10^4 steps each (the run).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

#include "interpreter/winning/AgentGame.h"

namespace btsynth::interp::test {
namespace {

struct Lake {
  ProductSpec spec;
  uint32_t robot = 0, beast = 0;
  std::vector<std::vector<uint8_t>> goals;
};

ProductSpec lakeSpec(int32_t n) {
  ProductSpec s;
  s.rows = s.cols = n;
  s.robotFree.assign(size_t(n * n), 1);
  s.agentFree.assign(size_t(n * n), 1);   // the beast crosses holes
  s.every = 2;
  s.behaviour = ProductSpec::Behaviour::Chase;
  return s;
}

// 11 % holes and 4 % goals at random; the robot at (1,1), the beast at (n-1, n).
Lake randomLake(int32_t n, uint32_t seed) {
  Lake l;
  l.spec = lakeSpec(n);
  l.robot = 0;
  l.beast = uint32_t((n - 2) * n + n - 1);
  std::mt19937 rng(seed);
  for (uint32_t c = 0; c < uint32_t(n * n); ++c) {
    if (c == l.robot || c == l.beast) continue;
    const uint32_t draw = rng() % 100;
    if (draw < 11) l.spec.robotFree[c] = 0;
    else if (draw < 15) {
      l.goals.emplace_back(size_t(n * n), 0);
      l.goals.back()[c] = 1;
    }
  }
  if (l.goals.empty()) {
    l.goals.emplace_back(size_t(n * n), 0);
    l.goals.back()[size_t(n * n - 1)] = 1;
  }
  return l;
}

Lake effbtLake(const std::string& path) {
  std::ifstream in(path);
  Lake l;
  int32_t n = 0;
  int ar = 1, ac = 1, br = 1, bc = 1;
  std::vector<std::pair<int, int>> holes, goals;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    std::string key;
    int r = 0, c = 0;
    s >> key;
    if (key == "size") s >> n;
    else if (key == "agent") s >> ar >> ac;
    else if (key == "beast") s >> br >> bc;
    else if (key == "hole" && (s >> r >> c)) holes.push_back({r, c});
    else if (key == "goal" && (s >> r >> c)) goals.push_back({r, c});
  }
  l.spec = lakeSpec(n);
  auto cell = [&](int r, int c) { return uint32_t((r - 1) * n + c - 1); };
  for (auto [r, c] : holes) l.spec.robotFree[cell(r, c)] = 0;
  for (auto [r, c] : goals) {
    l.goals.emplace_back(size_t(n * n), 0);
    l.goals.back()[cell(r, c)] = 1;
  }
  l.robot = cell(ar, ac);
  l.beast = cell(br, bc);
  return l;
}

struct RunCounts {
  size_t steps = 0, goalsReached = 0, minVisits = 0;
};

// One run of `steps` steps; fails the test on a hole, a meeting or a
// state outside the winning region.
RunCounts play(const Lake& lake, AgentPlan& plan, uint32_t seed, size_t steps) {
  std::mt19937 rng(seed);
  uint32_t robot = lake.robot;
  AgentState beast{lake.beast, 0};
  size_t goal = 0;
  std::vector<size_t> visits(lake.goals.size(), 0);
  RunCounts out;
  for (size_t t = 0; t < steps; ++t) {
    // As the tree does: a goal whose cell the robot is in is done, the
    // next one is due; at the only goal the robot holds.
    for (size_t k = 0; k < lake.goals.size() && lake.goals[goal][robot] && lake.goals.size() > 1; ++k)
      goal = (goal + 1) % lake.goals.size();
    auto to = plan.nextCell(goal, robot, beast);
    if (!to) to = plan.holdCell(robot, beast);
    if (!to) {
      ADD_FAILURE() << "step " << t << ": outside the winning region";
      return out;
    }
    EXPECT_TRUE(lake.spec.robotFree[*to]) << "step " << t << ": on a hole";
    EXPECT_NE(*to, beast.cell) << "step " << t << ": moved onto the beast";
    const std::vector<uint32_t> answers = plan.answers(beast, *to);
    const uint32_t next = answers[rng() % answers.size()];
    EXPECT_NE(next, *to) << "step " << t << ": the beast met the robot";
    if (testing::Test::HasFailure()) return out;
    // A visit: the robot arrives in a goal's cell (the checker's G F).
    for (size_t g = 0; g < lake.goals.size(); ++g)
      if (lake.goals[g][*to] && !lake.goals[g][robot]) ++visits[g];
    robot = *to;
    beast = {next, plan.nextPhase(beast.phase)};
    ++out.steps;
  }
  for (size_t v : visits) out.goalsReached += v;
  out.minVisits = *std::min_element(visits.begin(), visits.end());
  return out;
}

TEST(AgentPlan, WinsAgainstAChasingBeastOnRandomLakes) {
  size_t runs = 0, reached = 0, lakes = 0;
  for (uint32_t seed = 1; seed <= 12; ++seed) {
    const Lake lake = randomLake(10, seed);
    AgentPlan plan = AgentPlan::cycle(ProductGame(lake.spec), lake.goals);
    if (!plan.wins(lake.robot, {lake.beast, 0})) continue;
    ++lakes;
    for (uint32_t run = 1; run <= 4; ++run) {
      SCOPED_TRACE("lake " + std::to_string(seed) + ", run " + std::to_string(run));
      const RunCounts c = play(lake, plan, seed * 100 + run, 3000);
      if (HasFailure()) return;
      EXPECT_GE(c.minVisits, 3u) << "a goal was not visited again and again";
      reached += c.goalsReached;
      ++runs;
    }
  }
  std::printf("agent plan: %zu lakes won from the start, %zu runs of 3000 steps, %zu goals reached\n", lakes, runs,
              reached);
  EXPECT_GE(lakes, 6u);
}

// Every winning state of small random lakes, towards every goal: the move
// is to a neighbouring (or the same) free cell, never onto the beast, and
// every answer of the beast stays winning and lands in a lower rank of the
// goal's leg (at the goal, holding: every answer stays winning).
TEST(AgentPlan, EveryMoveMakesProgressWhateverTheBeastDoes) {
  size_t checked = 0;
  for (uint32_t seed = 1; seed <= 20; ++seed) {
    const Lake lake = randomLake(6, seed);
    AgentPlan plan = AgentPlan::cycle(ProductGame(lake.spec), lake.goals);
    const uint32_t n = uint32_t(plan.game().cells());
    for (uint32_t ph = 0; ph < 2; ++ph)
      for (uint32_t a = 0; a < n; ++a)
        for (uint32_t r = 0; r < n; ++r) {
          const AgentState beast{a, ph};
          if (!plan.wins(r, beast)) continue;
          for (size_t goal = 0; goal < lake.goals.size(); ++goal) {
            const uint32_t here = plan.rank(goal, r, beast);
            ASSERT_NE(here, ProductGame::kNoRank);
            const auto to = here > 0 ? plan.nextCell(goal, r, beast) : plan.holdCell(r, beast);
            ASSERT_TRUE(to.has_value());
            const int dr = int(*to / 6) - int(r / 6), dc = int(*to % 6) - int(r % 6);
            ASSERT_TRUE(std::abs(dr) <= 1 && std::abs(dc) <= 1 && lake.spec.robotFree[*to] && *to != a);
            for (uint32_t a2 : plan.answers(beast, *to)) {
              const AgentState next{a2, (ph + 1) % 2};
              ASSERT_NE(a2, *to);
              ASSERT_TRUE(plan.wins(*to, next));
              if (here > 0) {
                ASSERT_LT(plan.rank(goal, *to, next), here);
              }
            }
            ++checked;
          }
        }
  }
  std::printf("agent plan: %zu (state, goal) moves checked\n", checked);
  EXPECT_GT(checked, 1000u);
}

TEST(AgentPlan, WinsEffBTsLake32Under20Seeds) {
  if (!std::getenv("BTSYNTH_FROZENLAKE_RUNS")) GTEST_SKIP() << "long mode: BTSYNTH_FROZENLAKE_RUNS=1";
  const Lake lake = effbtLake(std::string(BTSYNTH_BENCH_AGENTS_DIR) + "/frozenlake_32.txt");
  AgentPlan plan = AgentPlan::cycle(ProductGame(lake.spec), lake.goals);
  ASSERT_TRUE(plan.wins(lake.robot, {lake.beast, 0}));
  size_t least = SIZE_MAX, reached = 0;
  for (uint32_t seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const RunCounts c = play(lake, plan, seed, 10000);
    if (HasFailure()) return;
    least = std::min(least, c.minVisits);
    reached += c.goalsReached;
  }
  std::printf("EffBT's 32×32: 20 runs of 10^4 steps, %zu goals reached, every goal at least %zu times a run\n", reached,
              least);
  EXPECT_GE(least, 2u);
}

}  // namespace
}  // namespace btsynth::interp::test
