// SPDX-License-Identifier: GPL-3.0-or-later
// Why a move cannot be won from some cells, in cells: the claims an
// unrealizability message makes (WinningRegion.cpp prints them; the
// property test tests/interpreter/core/ExactGameTest.cpp re-checks each
// against a brute-force solver).
//
// Each start cell the attractor misses fails in one of two ways:
// - walled: the cells the robot can walk to from it inside `within`
//   (every move taken as intended, no slides) meet no target cell. The
//   cells just outside that region are the cut: free cells outside
//   `within` (a zone, a response's bad cells) and, if any, obstacles.
// - sliding: it could walk to the target, but not force it: the ice on
//   the way may slide it off. Each slide named is a slippery cell of that
//   region outside the attractor, one of whose outcomes is outside it too.
#pragma once

#include <utility>
#include <vector>

#include "interpreter/model/CellSet.h"
#include "interpreter/winning/CellBits.h"
#include "interpreter/winning/Fixpoints.h"
#include "interpreter/winning/Game.h"

namespace btsynth::interp {

struct CutRequest {
  const Game* game = nullptr;
  const CellBits* within = nullptr;    // the move's safe set
  const Attractor* attractor = nullptr;   // its attractor inside `within`
  CellSet from;                         // start cells outside the attractor
  // Next-step responses (reachFixpointLimited): where a demand's trigger
  // holds only moves into its answer count. Null: no limits.
  const std::vector<ResponseDemand>* demands = nullptr;
};

struct Slide {
  CellIndex from = 0, to = 0;   // a move that starts in `from` may end in `to`
  friend bool operator==(const Slide&, const Slide&) = default;
};

struct CutResult {
  CellSet walled;               // start cells whose own region meets no target cell
  CellSet cut;                  // free cells outside `within` bordering those regions
  bool obstacles = false;       // the regions border obstacles too
  CellSet sliding;              // start cells that can walk to the target, not force it
  std::vector<Slide> slides;    // the slides that defeat them (sorted, at most one per ice cell)
  // ... or the moves next-step responses hold back: from a cell where some
  // may be due to an attractor cell outside their answer (sorted).
  std::vector<Slide> heldBack;
};

CutResult cutOf(const CutRequest& request);

}  // namespace btsynth::interp
