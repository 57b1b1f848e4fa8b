// SPDX-License-Identifier: GPL-3.0-or-later
// The product game of the robot and one environment agent (issue 12): a
// state is (robot cell r, agent cell a, wait phase φ). The robot moves
// first (it stays or makes one of its moves), then the agent answers: in
// its move phase (φ = 0) with any move of its set that its behaviour
// allows, otherwise it stays; φ then advances modulo `every`. The robot
// meets the agent, which is unsafe, if it moves into the agent's cell or
// the agent moves into the robot's (docs/semantics.md, "Environment
// agents": both move between cell centres in one step, the robot first).
//
// A set of states is stored as one block per (φ, a): the robot's cells as
// row-major words, so CPre runs 64 robot cells at a time, and a block's
// CPre reads only the blocks of the agent's answers (the robot's cell
// inner, the agent's outer). The fixpoints iterate over blocks with a
// worklist: a block is recomputed only when a block it reads changed, and
// only in the words near those that changed (a wave of the attractor
// crosses a few of the robot's rows at a time).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace btsynth::interp {

// FCL-style plain request: what the product is made of.
struct ProductSpec {
  int32_t rows = 0, cols = 0;
  bool robotMoves8 = true;           // the robot's moves: 4 or 8 neighbours, and staying
  bool agentMoves8 = true;           // the agent's
  std::vector<uint8_t> robotFree;    // rows*cols, row-major: where the robot may stand (no hole, no obstacle)
  std::vector<uint8_t> agentFree;    // where the agent may stand (its region; holes allowed)
  uint32_t every = 1;                // the agent moves on one step in `every` (φ = 0), waits on the others
  enum class Behaviour : uint8_t { Free, Chase };
  // Free: any move of its set. Chase: in each coordinate that differs from
  // the robot's (after the robot's move) by 2 or more it must step towards
  // the robot; otherwise free. Where no move of its set (inside its region)
  // keeps that rule, the moves that keep it in one such coordinate, else it
  // stays (4 moves cannot close two coordinates at once).
  Behaviour behaviour = Behaviour::Free;
  // The sum of the robot's and the agent's footprint radii, in cells (0:
  // cells only). Both move between cell centres in one step, in step with
  // each other; a robot move whose swept footprint would touch the agent's
  // for one of its answers is unsafe (touches()). Must be below 1: two
  // centres a cell or more apart at the end of a step cannot touch.
  double touch = 0;
  // Where the robot may move from each cell (besides staying), when the
  // world's abstraction forbids some moves between free cells (a diagonal
  // that cuts an obstacle's corner): rows*cols lists of cells, or empty
  // for every free neighbour.
  std::vector<std::vector<uint32_t>> robotMoves;
  // G conjuncts that read where the agent is (near(R, B), at(B, p)): per
  // agent cell, the robot cells where they hold, ((rows*cols + 63) / 64)
  // words each; empty: wherever the robot is free.
  std::vector<uint64_t> robotOkByAgent;
};

// Whether the robot moving r -> r2 and the agent a -> a2 in the same step
// (both at constant speed, cell centres, `cols` columns) come within
// `touch` cells of each other.
bool touches(uint32_t r, uint32_t r2, uint32_t a, uint32_t a2, int32_t cols, double touch);

// A set of product states, block (φ, a) after block.
class ProductSet {
 public:
  ProductSet() = default;
  ProductSet(size_t blocks, size_t wordsPerBlock, bool value = false)
      : wpb_(wordsPerBlock), w_(blocks * wordsPerBlock, value ? ~uint64_t{0} : 0) {}
  uint64_t* block(size_t b) { return w_.data() + b * wpb_; }
  const uint64_t* block(size_t b) const { return w_.data() + b * wpb_; }
  size_t wordsPerBlock() const { return wpb_; }
  size_t blocks() const { return wpb_ ? w_.size() / wpb_ : 0; }
  size_t count() const;
  friend bool operator==(const ProductSet&, const ProductSet&) = default;

 private:
  size_t wpb_ = 0;
  std::vector<uint64_t> w_;
};

struct ProductStats {
  size_t outerRounds = 0;       // of the generalized Büchi game's greatest fixpoint
  size_t blockUpdates = 0;      // block CPre computations, over all fixpoints
  size_t shortcuts = 0;         // goals' attractors stopped at a target whose attractor fills z (buchi())
};

class ProductGame {
 public:
  explicit ProductGame(ProductSpec spec);

  const ProductSpec& spec() const { return spec_; }
  size_t cells() const { return size_t(spec_.rows) * size_t(spec_.cols); }
  uint64_t states() const { return uint64_t(cells()) * cells() * spec_.every; }
  size_t blockOf(uint32_t agent, uint32_t phase) const { return size_t(phase) * cells() + agent; }
  bool test(const ProductSet& s, uint32_t robot, uint32_t agent, uint32_t phase) const {
    return (s.block(blockOf(agent, phase))[robot >> 6] >> (robot & 63)) & 1;
  }
  ProductSet none() const { return ProductSet(blocks(), wpb_); }

  // The robot on a free cell, not on the agent's (the agent on its region).
  ProductSet safe() const;
  // The states from which the robot can force the next state into x.
  ProductSet cpre(const ProductSet& x, ProductStats* stats = nullptr) const;
  // μY. within ∩ (target ∪ CPre(Y)).
  ProductSet attractor(const ProductSet& target, const ProductSet& within, ProductStats* stats = nullptr) const;
  // The same, with each state's rank: 0 in the target, else the number of
  // the block update that added it (a move from it lands, whatever the
  // agent answers, in states of lower rank: the strategy's progress
  // measure). kNoRank outside. rank[block * cells() + robot].
  static constexpr uint32_t kNoRank = 0xFFFFFFFFu;
  ProductSet rankedAttractor(const ProductSet& target, const ProductSet& within, std::vector<uint32_t>& rank) const;
  // νZ. ∩_i μY. safe ∩ ((goal_i ∩ CPre(Z)) ∪ CPre(Y)): safe for ever and
  // every goal (robot cells, each rows*cols) visited infinitely often.
  ProductSet buchi(const std::vector<std::vector<uint8_t>>& goals, ProductStats* stats = nullptr) const;
  // νX. good ∩ CPre(X): where the robot can stay in `good` for ever.
  ProductSet safety(const ProductSet& good, ProductStats* stats = nullptr) const;
  // μY. safe ∩ (goal ∪ CPre(Y)).
  ProductSet reach(const std::vector<uint8_t>& goal, ProductStats* stats = nullptr) const;

  // The agent's answers from a in phase φ once the robot is at rAfter:
  // f(a') for each (a' = a when it waits).
  template <class F> void forEachAnswer(uint32_t a, uint32_t phase, uint32_t rAfter, F&& f) const {
    const Answers& z = answers_[a].zone[phase == 0 ? zoneOf(a, rAfter) : kWaitZone];
    for (uint8_t i = 0; i < z.count; ++i) f(z.cell[i]);
  }
  // The robot's moves from r: f(r2) for staying and each move.
  template <class F> void forEachRobotMove(uint32_t r, F&& f) const {
    f(r);
    if (!spec_.robotMoves.empty()) {
      for (uint32_t n : spec_.robotMoves[r]) f(n);
      return;
    }
    forEachFreeNeighbour(r, f);
  }
  // The free cells one robot move (4 or 8 neighbours) from r, without the
  // world's forbidden moves: f(n) for each, in row-major order.
  template <class F> void forEachFreeNeighbour(uint32_t r, F&& f) const {
    const int32_t rr = int32_t(r) / spec_.cols, rc = int32_t(r) % spec_.cols;
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        if ((dr == 0 && dc == 0) || (!spec_.robotMoves8 && dr != 0 && dc != 0)) continue;
        const int32_t nr = rr + dr, nc = rc + dc;
        if (nr < 0 || nc < 0 || nr >= spec_.rows || nc >= spec_.cols) continue;
        const uint32_t n = uint32_t(nr * spec_.cols + nc);
        if (spec_.robotFree[n]) f(n);
      }
  }
  // Whether the robot's move r -> r2 is safe against every answer of the
  // agent from (a, phase) and every answer's state is in x.
  bool moveWins(const ProductSet& x, uint32_t r, uint32_t r2, uint32_t a, uint32_t phase) const;

 private:
  // The agent's answers from a, by where the robot is after its move: for
  // Chase, 3×3 zones (each coordinate: 2 or more below, within 1, 2 or more
  // above); for Free, every zone the same. Zone 9: waiting.
  static constexpr int kWaitZone = 9;
  struct Answers {
    uint8_t count = 0;
    uint32_t cell[9] = {};
    uint8_t move[9] = {};   // each answer's step, (dr + 1) * 3 + (dc + 1)
  };
  struct AgentAnswers {
    Answers zone[10];
  };
  int zoneOf(uint32_t a, uint32_t r) const;
  size_t blocks() const { return cells() * spec_.every; }
  // A range of a block's words, [lo, hi).
  struct Words {
    size_t lo = 0, hi = 0;
    bool empty() const { return lo >= hi; }
  };
  // cpreBlock's scratch, in blocks of wpb_ words: where the robot may move
  // to, and one working block.
  static constexpr size_t kScratchBlocks = 2;
  // CPre of block b into out's words w (out has wpb_ words; the others are
  // left undefined; scratch has kScratchBlocks * wpb_): word-parallel, then the robot cells near the agent
  // (touch > 0) and the irregular ones state by state — only those in
  // `care` (wpb_ words, or all): a fixpoint asks only for the states whose
  // answer can change it (the attractor: those not yet in it).
  void cpreBlock(const ProductSet& x, size_t b, uint64_t* out, uint64_t* scratch, Words w,
                 const uint64_t* care = nullptr) const;
  // CPre of one state, move by move.
  bool cpreState(const ProductSet& x, uint32_t r, uint32_t a, uint32_t phase) const;
  // The word-parallel part, exact in words w.
  void cpreWords(const ProductSet& x, size_t b, uint64_t* out, uint64_t* scratch, Words w) const;
  // The words of a block's CPre that may change when words w of a block it
  // reads changed: a robot move reaches cols + 1 cells, so reach_ words
  // either side (the word-parallel pull-back reads that far too).
  Words readersWords(Words w) const { return {w.lo > reach_ ? w.lo - reach_ : 0, std::min(wpb_, w.hi + reach_)}; }
  // The blocks whose CPre reads block b.
  template <class F> void forEachReader(size_t b, F&& f) const;
  // `until` (optional): stop as soon as y holds every state of it, and
  // say in `reached` whether it did; y is then below the attractor.
  ProductSet attractorImpl(const ProductSet& target, const ProductSet& within, ProductStats* stats,
                           std::vector<uint32_t>* rank, const ProductSet* until = nullptr,
                           bool* reached = nullptr) const;
  // Runs `step(b, words)` over a worklist of blocks until no block
  // changes: step recomputes those words of block b and returns the range
  // of its words that changed (empty: none).
  template <class Step> void untilStable(Step&& step) const;
  // ... or until stop() says so (asked after each block that changed);
  // with `changedFrom`, the first blocks asked are only those that read
  // its non-empty words, only near them (a least fixpoint from it: no
  // other state's CPre can hold yet).
  template <class Step, class Stop>
  void untilStable(Step&& step, Stop&& stop, const ProductSet* changedFrom) const;

  ProductSpec spec_;
  size_t wpb_ = 0;
  size_t reach_ = 0;                         // readersWords' margin: cols / 64 + 2
  std::vector<uint64_t> robotFree_;          // wpb_ words
  std::vector<uint64_t> notLastCol_, notFirstCol_;   // masks for moves across a row's end
  std::vector<uint64_t> allCells_;           // every cell's bit (the mask of a move along a column)
  std::vector<uint64_t> colZone_;            // per (agent column, zone column): robot cells, wpb_ words
  static constexpr uint64_t kParallelStates = uint64_t(1) << 16;   // below, one thread
  std::vector<uint32_t> irregular_;          // robot cells whose moves spec_.robotMoves restricts
  // touches() by the agent's offset from the robot (each coordinate -2..2)
  // and both moves (-1..1 each): [((oy+2)*5 + ox+2)*81 + robot move*9 + agent move]
  std::vector<uint8_t> touchTable_;
  // The offsets where a touch can happen that the cells alone do not rule out.
  std::vector<std::pair<int32_t, int32_t>> touchOffsets_;
  // The answers' zone for the agent at a once the robot is at rAfter.
  const Answers& answersOf(uint32_t a, uint32_t phase, uint32_t rAfter) const {
    return answers_[a].zone[phase == 0 ? zoneOf(a, rAfter) : kWaitZone];
  }
  std::vector<AgentAnswers> answers_;        // per agent cell
  std::vector<std::vector<uint32_t>> from_;  // per agent cell: the cells whose answers may reach it
};

}  // namespace btsynth::interp
