// SPDX-License-Identifier: GPL-3.0-or-later
// Property tests: random walks on random small grids make valid traces
// that pass, with a mission built to hold on them; one corrupted line of
// any kind makes the check fail.
#include <gtest/gtest.h>

#include <cctype>
#include <random>
#include <set>

#include <nlohmann/json.hpp>

#include "interpreter/check/TraceCheck.h"

namespace btsynth::check {
namespace {

using nlohmann::json;

json cellJson(GridCell c) { return json::array({c.row, c.col}); }

struct Walk {
  std::vector<json> lines;
  std::vector<size_t> moves;      // indices of move lines
  std::vector<size_t> arrivals;   // indices of cell lines that end a move
};

class WalkMaker {
 public:
  explicit WalkMaker(uint32_t seed) : rng_(seed) {}

  Walk make() {
    for (;;) {
      rows_ = pick(2, 6);
      cols_ = pick(2, 6);
      moves_ = pick(0, 1) ? 8 : 4;
      blocked_.clear();
      slippery_.clear();
      for (int64_t r = 1; r <= rows_; ++r)
        for (int64_t c = 1; c <= cols_; ++c) {
          if (pick(0, 4) == 0) blocked_.insert({r, c});
          else if (pick(0, 4) == 0) slippery_.insert({r, c});
        }
      std::vector<GridCell> starts;
      for (int64_t r = 1; r <= rows_; ++r)
        for (int64_t c = 1; c <= cols_; ++c)
          if (!blocked_.count({r, c}) && !neighbours({r, c}).empty()) starts.push_back({r, c});
      if (!starts.empty()) return walkFrom(starts[pick(0, static_cast<int>(starts.size()) - 1)]);
    }
  }

 private:
  int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }

  std::vector<GridCell> neighbours(GridCell c) const {
    std::vector<GridCell> out;
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        if ((dr == 0 && dc == 0) || (moves_ == 4 && dr != 0 && dc != 0)) continue;
        GridCell n{c.row + dr, c.col + dc};
        if (n.row >= 1 && n.row <= rows_ && n.col >= 1 && n.col <= cols_ && !blocked_.count(n)) out.push_back(n);
      }
    return out;
  }

  json at(int64_t tick, const char* ev) {
    json j;
    j["t"] = tick * 0.1;   // drifts in binary, as sums of ticks do
    j["ev"] = ev;
    return j;
  }

  // Facts, events and inputs that the mission ignores or that keep it true.
  void noise(Walk& w, int64_t tick) {
    switch (pick(0, 5)) {
      case 0: {
        json f = at(tick, "fact");
        f["fact"] = "at(O, (" + std::to_string(pick(1, static_cast<int>(rows_))) + "," +
                    std::to_string(pick(1, static_cast<int>(cols_))) + "))";
        f["value"] = pick(0, 1) == 1;
        w.lines.push_back(f);
        break;
      }
      case 1: {
        json e = at(tick, "emit");
        e["event"] = "image(p1)";
        w.lines.push_back(e);
        break;
      }
      case 2: {
        json i = at(tick, "input");
        i["name"] = "alarm";
        i["value"] = pick(0, 1) == 1;
        w.lines.push_back(i);
        break;
      }
      default: break;
    }
  }

  Walk walkFrom(GridCell start) {
    // The walk first, then the world line, whose regions depend on it.
    Walk body;
    std::set<GridCell> visited{start};
    GridCell cur = start;
    int64_t tick = 0;
    {
      json c = at(0, "cell");
      c["robot"] = "R";
      c["cell"] = cellJson(start);
      body.lines.push_back(c);
    }
    int steps = pick(3, 30);
    for (int s = 0; s < steps; ++s) {
      for (int wait = pick(0, 3); wait > 0; --wait) {
        tick += pick(1, 4);
        noise(body, tick);
      }
      std::vector<GridCell> next = neighbours(cur);
      GridCell intended = next[pick(0, static_cast<int>(next.size()) - 1)];
      GridCell to = slippery_.count(cur) ? next[pick(0, static_cast<int>(next.size()) - 1)] : intended;
      json m = at(tick, "move");
      m["robot"] = "R";
      m["from"] = cellJson(cur);
      m["to"] = cellJson(to);
      m["intended"] = cellJson(intended);
      body.moves.push_back(body.lines.size());
      body.lines.push_back(m);
      int64_t arrive = tick + pick(5, 14);
      while (tick + 3 < arrive && pick(0, 1)) noise(body, tick += 3);   // while in transit
      tick = arrive;
      json c = at(tick, "cell");
      c["robot"] = "R";
      c["cell"] = cellJson(to);
      body.arrivals.push_back(body.lines.size());
      body.lines.push_back(c);
      noise(body, tick);
      cur = to;
      visited.insert(cur);
    }

    json world = at(0, "world");
    world["rows"] = rows_;
    world["cols"] = cols_;
    world["cell"] = 1.0;
    world["moves"] = moves_;
    world["blocked"] = json::array();
    for (GridCell b : blocked_) world["blocked"].push_back(cellJson(b));
    world["slippery"] = json::array();
    for (GridCell s : slippery_) world["slippery"].push_back(cellJson(s));
    json all = json::array(), unvisited = json::array();
    for (int64_t r = 1; r <= rows_; ++r)
      for (int64_t c = 1; c <= cols_; ++c) {
        all.push_back(cellJson({r, c}));
        if (!visited.count({r, c})) unvisited.push_back(cellJson({r, c}));
      }
    world["regions"] = {{"ALL", all}, {"NV", unvisited}, {"LAST", json::array({cellJson(cur)})}};
    world["tick"] = 0.1;
    world["inputs"] = json::array({"alarm"});
    world["robots"] = json::array({{{"name", "R"}, {"radius", 0.3}, {"speed", 1.0}}});

    json mission = at(0, "mission");
    mission["name"] = "walk";
    mission["formula"] =
        "G !NV & F LAST & GF LAST & G (alarm -> F ALL) & G (alarm -> X ALL) & G (alarm -> G ALL) & G at(R, ALL)";
    mission["status"] = "synthesized";
    mission["bt_nodes"] = 9;
    json startLine = at(0, "start");
    startLine["mission"] = "walk";
    json done = at(tick, "done");
    done["mission"] = "walk";
    done["cycles"] = 1;

    Walk w;
    w.lines = {world, mission, startLine};
    for (size_t& i : body.moves) i += 3;
    for (size_t& i : body.arrivals) i += 3;
    w.moves = body.moves;
    w.arrivals = body.arrivals;
    w.lines.insert(w.lines.end(), body.lines.begin(), body.lines.end());
    w.lines.push_back(done);
    return w;
  }

  std::mt19937 rng_;
  int64_t rows_ = 0, cols_ = 0;
  int moves_ = 4;
  std::set<GridCell> blocked_, slippery_;
};

std::vector<std::string> textOf(const std::vector<json>& lines) {
  std::vector<std::string> out;
  for (const json& j : lines) out.push_back(j.dump());
  return out;
}

TraceCheckResult check(const std::vector<std::string>& lines) {
  return checkTrace(parseTraceLines(lines), "<walk>");
}

enum class Corruption { MoveTooFar, DropArrival, WrongArrival, OffTick, Truncate, Collision, DoubleMove, Swap, WrongType };
constexpr int kCorruptions = 9;

// Applies one corruption that the rules must catch; false when this walk has
// no line it applies to.
bool corrupt(Walk w, Corruption kind, std::mt19937& rng, std::vector<std::string>& out) {
  auto any = [&](const std::vector<size_t>& v) { return v[rng() % v.size()]; };
  std::vector<json>& lines = w.lines;
  switch (kind) {
    case Corruption::MoveTooFar: {
      json& m = lines[any(w.moves)];
      m["to"] = json::array({m["from"][0].get<int64_t>() + 2, m["from"][1]});
      break;
    }
    case Corruption::DropArrival: {
      // One that a later move follows, so the robot is caught still moving.
      std::vector<size_t> followed(w.arrivals.begin(), w.arrivals.end() - 1);
      if (followed.empty()) return false;
      lines.erase(lines.begin() + static_cast<long>(any(followed)));
      break;
    }
    case Corruption::WrongArrival: {
      json& c = lines[any(w.arrivals)];
      c["cell"] = json::array({c["cell"][0].get<int64_t>() + 1, c["cell"][1]});
      break;
    }
    case Corruption::OffTick: {
      json& l = lines[1 + rng() % (lines.size() - 1)];
      l["t"] = l["t"].get<double>() + 0.05;
      break;
    }
    case Corruption::Truncate: {
      out = textOf(lines);
      std::string& s = out[rng() % out.size()];
      s.resize(1 + rng() % (s.size() - 1));
      return true;
    }
    case Corruption::Collision: {
      size_t i = 1 + rng() % (lines.size() - 1);
      json k = {{"t", lines[i]["t"]}, {"ev", "collision"}, {"robot", "R"}, {"with", "wall"}};
      lines.insert(lines.begin() + static_cast<long>(i) + 1, k);
      break;
    }
    case Corruption::DoubleMove: {
      size_t i = any(w.moves);
      lines.insert(lines.begin() + static_cast<long>(i) + 1, lines[i]);
      break;
    }
    case Corruption::Swap: {
      // Two neighbouring lines at different times, written out of order.
      std::vector<size_t> steps;
      for (size_t i = 0; i + 1 < lines.size(); ++i)
        if (lines[i + 1]["t"].get<double>() > lines[i]["t"].get<double>() + 0.05) steps.push_back(i);
      if (steps.empty()) return false;
      size_t i = any(steps);
      std::swap(lines[i], lines[i + 1]);
      break;
    }
    case Corruption::WrongType: {
      json& l = lines[rng() % lines.size()];
      l[l.contains("mission") ? "mission" : "t"] = json::array();
      break;
    }
  }
  out = textOf(lines);
  return true;
}

TEST(Property, RandomWalksPass) {
  for (uint32_t seed = 1; seed <= 200; ++seed) {
    Walk w = WalkMaker(seed).make();
    TraceCheckResult r = check(textOf(w.lines));
    ASSERT_TRUE(r.ok) << "seed " << seed << "\n" << r.report;
    ASSERT_EQ(r.runs.size(), 1u);
    EXPECT_EQ(r.runs[0].verdict, MissionVerdict::Satisfied) << "seed " << seed << "\n" << r.report;
    EXPECT_EQ(r.runs[0].conjuncts.size(), 7u);
  }
}

TEST(Property, OneCorruptedLineFails) {
  std::mt19937 rng(99);
  int applied[kCorruptions] = {};
  for (uint32_t seed = 1; seed <= 200; ++seed) {
    Walk w = WalkMaker(seed).make();
    for (int k = 0; k < kCorruptions; ++k) {
      std::vector<std::string> lines;
      if (!corrupt(w, static_cast<Corruption>(k), rng, lines)) continue;
      ++applied[k];
      TraceCheckResult r = check(lines);
      EXPECT_FALSE(r.ok) << "seed " << seed << ", corruption " << k << "\n" << r.report;
    }
  }
  for (int k = 0; k < kCorruptions; ++k) EXPECT_GT(applied[k], 60) << "corruption " << k;
}

// Mutated walks, mostly still valid JSON with odd values (digits changed,
// signs flipped): the checker never crashes, a malformed trace never
// passes, and the report always ends with its verdict line.
TEST(Property, MutatedWalksNeverCrashTheChecker) {
  std::mt19937 rng(7);
  const std::string alphabet = "0123456789-9e+.,]}\"";
  int failed = 0;
  for (uint32_t seed = 1; seed <= 200; ++seed) {
    std::vector<std::string> lines = textOf(WalkMaker(seed).make().lines);
    for (int k = 1 + static_cast<int>(rng() % 3); k > 0; --k) {
      std::string& l = lines[rng() % lines.size()];
      size_t pos = rng() % l.size();
      // Digits mostly: the line stays JSON but says something else.
      if (std::isdigit(static_cast<unsigned char>(l[pos])) || rng() % 4 == 0) l[pos] = alphabet[rng() % alphabet.size()];
    }
    TraceParseResult parsed = parseTraceLines(lines);
    TraceCheckResult r = checkTrace(parsed, "<m>");
    if (!parsed.ok()) {
      EXPECT_FALSE(r.ok);
    }
    ASSERT_GE(r.report.size(), 2u);
    std::string last = r.report.substr(r.report.rfind('\n', r.report.size() - 2) + 1);
    EXPECT_EQ(last.rfind(r.ok ? "<m>: ok\n" : "<m>: FAILED", 0), 0u) << r.report;
    failed += !r.ok;
  }
  EXPECT_GT(failed, 50);
}

// The mission part alone catches a walk into a forbidden region.
TEST(Property, EnteringAVisitedCellViolatesAvoidingIt) {
  for (uint32_t seed = 1; seed <= 100; ++seed) {
    Walk w = WalkMaker(seed).make();
    w.lines[1]["formula"] = "G !LAST";   // LAST is where the walk ends
    TraceCheckResult r = check(textOf(w.lines));
    EXPECT_FALSE(r.ok) << "seed " << seed;
    ASSERT_EQ(r.runs.size(), 1u);
    EXPECT_EQ(r.runs[0].verdict, MissionVerdict::Violated);
    EXPECT_TRUE(r.gridViolations.empty());
  }
}

}  // namespace
}  // namespace btsynth::check
