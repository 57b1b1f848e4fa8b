// SPDX-License-Identifier: GPL-3.0-or-later
// Helpers shared by the core tests: small worlds drawn as text, cell sets by
// (row, col), and a Session run that captures its transcript.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <initializer_list>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "interpreter/session/Session.h"
#include "interpreter/winning/CellBits.h"
#include "interpreter/winning/Fixpoints.h"
#include "interpreter/winning/Game.h"
#include "lang/Source.h"
#include "world/GridWorld.h"

namespace btsynth::interp::test {

// The number of random cases a property test draws: the environment
// variable `name` (its long mode) or `fallback` (the suite's short mode).
inline uint32_t caseCount(const char* name, uint32_t fallback) {
  if (const char* n = std::getenv(name)) return uint32_t(std::strtoul(n, nullptr, 10));
  return fallback;
}

// Cell c of a row-major grid with `cols` columns as the language writes it, "(row,col)".
inline std::string cellText(int32_t cols, uint32_t c) {
  return "(" + std::to_string(c / uint32_t(cols) + 1) + "," + std::to_string(c % uint32_t(cols) + 1) + ")";
}

// A grid drawn row by row, row 1 first: '.' free, '#' a whole-cell
// obstacle, '~' slippery. The game keeps a reference to the world, so both
// live here together.
struct TextWorld {
  std::unique_ptr<world::GridWorld> world;
  std::unique_ptr<Game> game;

  size_t cells() const { return world->cellCount(); }
  CellIndex at(int32_t row, int32_t col) const { return world->indexOf(row, col); }
  // A set of cells by (row, col).
  CellBits bits(std::initializer_list<std::pair<int32_t, int32_t>> rc) const {
    CellBits b(cells());
    for (auto [r, c] : rc) b.set(at(r, c));
    return b;
  }
  CellBits all() const { return CellBits(cells(), true); }
  CellSet set(std::initializer_list<std::pair<int32_t, int32_t>> rc) const { return bits(rc).toCellSet(); }
};

inline TextWorld makeWorld(const std::vector<std::string>& rows, int moves = 4, double radius = 0.3) {
  TextWorld t;
  world::GridSpec spec;
  spec.rows = int32_t(rows.size());
  spec.cols = int32_t(rows.at(0).size());
  spec.cellSize = 1.0;
  spec.moves = moves;
  t.world = std::make_unique<world::GridWorld>(spec, radius);
  std::vector<world::Obstacle> obstacles;
  for (int32_t r = 1; r <= spec.rows; ++r)
    for (int32_t c = 1; c <= spec.cols; ++c) {
      const char ch = rows[size_t(r - 1)].at(size_t(c - 1));
      if (ch == '#') {
        world::Obstacle o;
        o.kind = world::Obstacle::Kind::Cell;
        o.row = r;
        o.col = c;
        o.label = "obstacle (" + std::to_string(r) + "," + std::to_string(c) + ")";
        obstacles.push_back(o);
      } else if (ch == '~') {
        t.world->setSlippery(t.world->indexOf(r, c), true);
      }
    }
  if (!obstacles.empty()) t.world->addObstacles(obstacles);
  t.game = std::make_unique<Game>(*t.world);
  return t;
}

// The layers of an attractor drawn like the world: the layer number per
// cell (one character, base 36), '#' blocked, 'x' outside.
inline std::vector<std::string> layerMap(const TextWorld& t, const Attractor& a) {
  std::vector<std::string> out;
  const auto& spec = t.world->spec();
  for (int32_t r = 1; r <= spec.rows; ++r) {
    std::string line;
    for (int32_t c = 1; c <= spec.cols; ++c) {
      const CellIndex i = t.at(r, c);
      const uint32_t l = a.layerOf(i);
      if (!t.world->isFree(i)) line += '#';
      else if (l == kNoLayer) line += 'x';
      else line += l < 10 ? char('0' + l) : l < 36 ? char('a' + (l - 10)) : '?';
    }
    out.push_back(line);
  }
  return out;
}

// The cells of a set as "(r,c)" in index order, for readable failures.
inline std::string cellsText(const TextWorld& t, const CellBits& b) {
  std::string s;
  b.forEach([&](CellIndex c) {
    s += (s.empty() ? "" : " ") + std::string("(") + std::to_string(t.world->rowOf(c)) + "," +
         std::to_string(t.world->colOf(c)) + ")";
  });
  return s;
}

// One Session fed one source text: what it printed and how it ended.
struct SessionRun {
  RunStatus status = RunStatus::Ok;
  std::string out, err;
  // The lines of `out`, for exact line assertions.
  std::vector<std::string> lines() const {
    std::vector<std::string> v;
    std::istringstream in(out);
    for (std::string l; std::getline(in, l);) v.push_back(l);
    return v;
  }
  // The lines of `out` that start with `prefix` after leading spaces.
  std::vector<std::string> linesStarting(const std::string& prefix) const {
    std::vector<std::string> v;
    for (const auto& l : lines()) {
      const size_t b = l.find_first_not_of(' ');
      if (b != std::string::npos && l.compare(b, prefix.size(), prefix) == 0) v.push_back(l.substr(b));
    }
    return v;
  }
  bool hasLine(const std::string& exact) const {
    for (const auto& l : lines())
      if (l == exact) return true;
    return false;
  }
};

inline SessionRun runSession(const std::string& text, SessionOptions options = {}) {
  SessionRun r;
  std::ostringstream out, err;
  {
    Session s(std::move(options), out, err);
    r.status = s.runSource(lang::SourceBuffer("t.bts", text));
  }
  r.out = out.str();
  r.err = err.str();
  return r;
}

// Runs `script` then `run 3 cycles` (or `run`) and `check m`: whether the
// checker passed m (every check line ok, and its verdict satisfied).
inline bool runsSatisfy(const std::string& script, SessionOptions o, std::string& out, bool cycles = true) {
  auto r = runSession(script + (cycles ? "run 3 cycles\n" : "run\n") + "check m\n", std::move(o));
  out = r.out + r.err;
  if (r.status != RunStatus::Ok) return false;
  bool verdict = false;
  for (const auto& l : r.lines()) {
    if (l.rfind("  FAIL", 0) == 0) return false;
    verdict = verdict || l.rfind(cycles ? "m: satisfied so far" : "m: satisfied (", 0) == 0;
  }
  return verdict;
}

}  // namespace btsynth::interp::test
