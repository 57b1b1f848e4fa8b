// SPDX-License-Identifier: GPL-3.0-or-later
// The grid world and its abstraction, the paper's T_E = (S, A, delta, s0, Pi, L)
// restricted to what geometry decides: which cells the robot may stand in and
// which moves between neighbouring cells its swept footprint may make. FCL
// collision geometry decides both (world/CollisionScene.h); the result is kept
// in flat arrays and updated incrementally, only in the window of cells an
// added or removed obstacle can reach: free and slippery cells as row-major
// bitsets, the moves as one bit plane per direction in 8×8 tiles
// (world/Tiles.h), which the attractor's search shifts a tile at a time.
// That is 0.75 bytes a cell on a 4-move grid, 1.25 on an 8-move one.
//
// World frame: origin at the outer corner of cell (rows, 1), x along the
// columns, y towards row 1, z up; the centre of (r, c) is ((c-0.5)s, (rows-r+0.5)s).
//
// Not thread-safe: const queries count narrow-phase calls.
#pragma once

#include <atomic>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "world/CollisionScene.h"
#include "world/LargeArray.h"
#include "world/Grid.h"
#include "world/Obstacle.h"
#include "world/Tiles.h"

namespace btsynth::world {

class GridWorld {
 public:
  // Every cell starts free with every in-grid move; asserts 1 <= rows, cols,
  // rows*cols < 2^32, cellSize > 0, moves 4 or 8, robotRadius >= 0.
  GridWorld(GridSpec spec, double robotRadius);
  ~GridWorld();
  GridWorld(GridWorld&&) noexcept;
  GridWorld& operator=(GridWorld&&) noexcept;

  // ---- The grid -------------------------------------------------------------
  const GridSpec& spec() const { return spec_; }
  double robotRadius() const { return robotRadius_; }
  // The radius FCL sees: robotRadius plus the touching epsilon, so a footprint
  // that only touches an obstacle counts as a collision.
  double footprintRadius() const { return footprintRadius_; }
  size_t cellCount() const { return cellCount_; }
  int32_t rowOf(CellIndex c) const { return spec_.cell(c).row; }
  int32_t colOf(CellIndex c) const { return spec_.cell(c).col; }
  CellIndex indexOf(int32_t row, int32_t col) const {
    return spec_.index(Cell{row, col});
  }
  Eigen::Vector2d cellCentre(CellIndex c) const { return centreOf(rowOf(c), colOf(c)); }
  // The cell holding `p`; cells are half-open [lo, hi) in x and y.
  std::optional<CellIndex> cellAt(const Eigen::Vector2d& p) const;
  // The neighbour in the grid, free or not; nullopt past the edge.
  std::optional<CellIndex> neighbour(CellIndex c, Dir d) const;

  // ---- Building -------------------------------------------------------------
  // Ids are consecutive from obstacleSlots() and never reused.
  ObstacleId addObstacle(const Obstacle& o);
  // The same as adding one by one, but the broad phase is built in one go.
  // `cancel` (optional) is looked at every 1024 obstacles: false when it
  // stopped the work, and the world is then half built (throw it away).
  bool addObstacles(const std::vector<Obstacle>& os, const std::atomic<bool>* cancel = nullptr);
  // Re-queries only the cells and moves the obstacle could reach against the
  // obstacles that remain; asserts `id` is alive.
  void removeObstacle(ObstacleId id);
  const Obstacle& obstacle(ObstacleId id) const {
    assert(id < obstacles_.size());
    return obstacles_[id];
  }
  bool obstacleAlive(ObstacleId id) const { return id < alive_.size() && alive_[id] != 0; }
  size_t obstacleSlots() const { return obstacles_.size(); }
  void setSlippery(CellIndex c, bool slippery);

  // ---- The abstraction ------------------------------------------------------
  // The footprint at the cell's centre touches no obstacle.
  bool isFree(CellIndex c) const { return (free_[c >> 6] >> (c & 63)) & 1u; }
  // Bit dirBit(d): the move to that neighbour exists (both cells free, the
  // swept footprint touches nothing). 0 on non-free cells; only the four low
  // bits on a 4-move grid.
  uint8_t moveMask(CellIndex c) const {
    size_t t;
    unsigned b;
    tiles_.locate(c, t, b);
    const uint64_t* p = moves_.data() + t * size_t(spec_.moves);
    unsigned m = 0;
    for (int d = 0; d < spec_.moves; ++d) m |= unsigned((p[d] >> b) & 1u) << d;
    return uint8_t(m);
  }
  // Only a flag here: the game solver applies its non-deterministic delta.
  bool isSlippery(CellIndex c) const { return (slippery_[c >> 6] >> (c & 63)) & 1u; }
  std::vector<CellIndex> blockedCells() const;   // sorted
  size_t freeCellCount() const;                   // a popcount over the free words
  // Bytes held by the per-cell arrays (free and slippery bitsets, move planes).
  size_t abstractionBytes() const;

  // ---- The arrays, for the solver's word-at-a-time passes -------------------
  // Row-major bitsets of (cellCount() + 63) / 64 words.
  const uint64_t* freeWords() const { return free_.data(); }
  const uint64_t* slipperyWords() const { return slippery_.data(); }
  // The move planes: word t * spec().moves + d holds, for each cell of tile
  // t, whether its move in direction d exists (the bits of moveMask).
  const TileGrid& tiles() const { return tiles_; }
  const uint64_t* movePlanes() const { return moves_.data(); }

  // ---- Queries during execution ---------------------------------------------
  // The lowest-id obstacle the footprint centred at `centre` touches.
  std::optional<ObstacleId> footprintCollision(const Eigen::Vector2d& centre) const;
  // The footprint swept from a to b (a capsule) touches no obstacle.
  bool sweptFree(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  // FCL narrow-phase calls so far, building and querying alike.
  uint64_t narrowPhaseQueries() const { return scene_.narrowPhaseQueries(); }

 private:

  // An inclusive rectangle of cells; empty when r0 > r1 or c0 > c1.
  struct Window {
    int32_t r0 = 1, r1 = 0, c0 = 1, c1 = 0;
  };

  Eigen::Vector2d centreOf(int32_t row, int32_t col) const {
    return {(col - 0.5) * spec_.cellSize, (spec_.rows - row + 0.5) * spec_.cellSize};
  }
  Window cellsNear(const Aabb2& box, double pad) const;
  void resetMoves();
  void blockNear(ObstacleId id);
  void reopenNear(const Aabb2& box);
  void setFree(CellIndex c, bool on);
  void setMove(CellIndex a, Dir d, bool on);

  GridSpec spec_;
  double robotRadius_;
  double footprintRadius_;
  size_t cellCount_;
  size_t words_;                                  // 64-bit words per bitset
  LargeVector<uint64_t> free_;
  LargeVector<uint64_t> slippery_;
  TileGrid tiles_;
  LargeVector<uint64_t> moves_;                   // tileCount * moves words
  int64_t offset_[kDirCount];                     // index delta per direction
  std::vector<Dir> halfDirs_;                     // each undirected move once
  std::vector<Obstacle> obstacles_;
  std::vector<Aabb2> bounds_;                     // exact 2-D bounds per obstacle
  std::vector<uint8_t> alive_;
  CollisionScene scene_;
};

}  // namespace btsynth::world
