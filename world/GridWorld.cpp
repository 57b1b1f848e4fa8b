// SPDX-License-Identifier: GPL-3.0-or-later
#include "world/GridWorld.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <limits>

namespace btsynth::world {

namespace {
double touchEpsilon(double cellSize) { return 1e-9 * cellSize + 1e-12; }
}  // namespace

const char* dirName(Dir d) {
  static constexpr const char* names[kDirCount] = {"N", "E", "S", "W", "NE", "SE", "SW", "NW"};
  return names[unsigned(d)];
}

GridWorld::GridWorld(GridSpec spec, double robotRadius)
    : spec_(spec),
      robotRadius_(robotRadius),
      // Touching counts: a footprint exactly tangent to an obstacle overlaps
      // it by this epsilon, and FCL's tolerance is a tenth of it, so FCL
      // reports the contact whatever its rounding.
      footprintRadius_(robotRadius + touchEpsilon(spec.cellSize)),
      cellCount_(size_t(spec.rows) * size_t(spec.cols)),
      words_((cellCount_ + 63) / 64),
      scene_(footprintRadius_, 0.1 * touchEpsilon(spec.cellSize), spec.cellSize) {
  assert(spec.rows >= 1 && spec.cols >= 1);
  assert(cellCount_ <= size_t(std::numeric_limits<CellIndex>::max()));
  assert(spec.cellSize > 0 && (spec.moves == 4 || spec.moves == 8));
  assert(robotRadius >= 0);

  for (int d = 0; d < kDirCount; ++d) {
    offset_[d] = int64_t(dirRowStep(Dir(d))) * spec.cols + dirColStep(Dir(d));
  }
  halfDirs_ = {Dir::E, Dir::S};
  if (spec.moves == 8) halfDirs_.insert(halfDirs_.end(), {Dir::SE, Dir::SW});

  // 10^8 cells hold 75-125 MB: huge pages (world/LargeArray.h).
  free_.assign(words_, ~uint64_t{0});
  if (cellCount_ % 64 != 0) free_[words_ - 1] = (uint64_t(1) << (cellCount_ % 64)) - 1;
  slippery_.assign(words_, 0);
  tiles_ = TileGrid(spec.rows, spec.cols);
  moves_.resize(tiles_.tileCount() * size_t(spec.moves));
  resetMoves();
}

GridWorld::~GridWorld() = default;
GridWorld::GridWorld(GridWorld&&) noexcept = default;
GridWorld& GridWorld::operator=(GridWorld&&) noexcept = default;

// Every in-grid move: in direction d, the cells whose row and column both
// have a neighbour that way, a row mask per tile row and a column mask per
// tile column (padding cells are in neither).
void GridWorld::resetMoves() {
  const TileGrid& tg = tiles_;
  std::vector<uint64_t> rowMask(tg.tileRows()), colMask(tg.tileCols());
  for (int d = 0; d < spec_.moves; ++d) {
    const int32_t dr = dirRowStep(Dir(d)), dc = dirColStep(Dir(d));
    for (uint32_t tr = 0; tr < tg.tileRows(); ++tr) {
      uint64_t m = 0;
      for (int32_t i = 0; i < 8; ++i) {
        const int32_t r = int32_t(tr) * 8 + i, nr = r + dr;
        if (r < spec_.rows && nr >= 0 && nr < spec_.rows) m |= TileGrid::kRow0 << (8 * i);
      }
      rowMask[tr] = m;
    }
    for (uint32_t tc = 0; tc < tg.tileCols(); ++tc) {
      uint64_t m = 0;
      for (int32_t j = 0; j < 8; ++j) {
        const int32_t c = int32_t(tc) * 8 + j, nc = c + dc;
        if (c < spec_.cols && nc >= 0 && nc < spec_.cols) m |= TileGrid::kCol0 << j;
      }
      colMask[tc] = m;
    }
    for (uint32_t tr = 0; tr < tg.tileRows(); ++tr) {
      uint64_t* row = moves_.data() + size_t(tr) * tg.tileCols() * size_t(spec_.moves);
      for (uint32_t tc = 0; tc < tg.tileCols(); ++tc) row[size_t(tc) * size_t(spec_.moves) + size_t(d)] = rowMask[tr] & colMask[tc];
    }
  }
}

std::optional<CellIndex> GridWorld::cellAt(const Eigen::Vector2d& p) const {
  const double s = spec_.cellSize;
  // Written so that NaN fails too.
  if (!(p.x() >= 0 && p.x() < spec_.cols * s && p.y() >= 0 && p.y() < spec_.rows * s)) return std::nullopt;
  const int32_t col = std::min(int32_t(std::floor(p.x() / s)) + 1, spec_.cols);
  const int32_t row = std::max(spec_.rows - int32_t(std::floor(p.y() / s)), 1);
  return indexOf(row, col);
}

std::optional<CellIndex> GridWorld::neighbour(CellIndex c, Dir d) const {
  const int32_t r = rowOf(c) + dirRowStep(d), col = colOf(c) + dirColStep(d);
  if (r < 1 || r > spec_.rows || col < 1 || col > spec_.cols) return std::nullopt;
  return indexOf(r, col);
}

// The cells whose centres lie in `box` grown by `pad`, plus a sliver so that
// rounding never drops a cell the scene's exact filters would keep.
GridWorld::Window GridWorld::cellsNear(const Aabb2& box, double pad) const {
  const double s = spec_.cellSize, grow = pad + 1e-9 * s;
  const double xLo = box.lo.x() - grow, xHi = box.hi.x() + grow;
  const double yLo = box.lo.y() - grow, yHi = box.hi.y() + grow;
  // Centre x = (c - 0.5)s, centre y = (rows - r + 0.5)s.
  const double cLo = std::ceil(xLo / s + 0.5), cHi = std::floor(xHi / s + 0.5);
  const double rLo = std::ceil(spec_.rows + 0.5 - yHi / s), rHi = std::floor(spec_.rows + 0.5 - yLo / s);
  Window w;
  if (!(cLo <= cHi && rLo <= rHi) || cHi < 1 || rHi < 1 || cLo > spec_.cols || rLo > spec_.rows) return w;
  w.c0 = int32_t(std::max(cLo, 1.0));
  w.c1 = int32_t(std::min(cHi, double(spec_.cols)));
  w.r0 = int32_t(std::max(rLo, 1.0));
  w.r1 = int32_t(std::min(rHi, double(spec_.rows)));
  return w;
}

void GridWorld::setFree(CellIndex c, bool on) {
  const uint64_t bit = uint64_t(1) << (c & 63);
  free_[c >> 6] = on ? (free_[c >> 6] | bit) : (free_[c >> 6] & ~bit);
}

// Moves are kept at both ends, so a mask answers for one cell alone.
void GridWorld::setMove(CellIndex a, Dir d, bool on) {
  const CellIndex b = CellIndex(int64_t(a) + offset_[unsigned(d)]);
  auto put = [&](CellIndex c, Dir dir) {
    size_t t;
    unsigned bit;
    tiles_.locate(c, t, bit);
    uint64_t& plane = moves_[t * size_t(spec_.moves) + unsigned(dir)];
    plane = on ? (plane | (uint64_t{1} << bit)) : (plane & ~(uint64_t{1} << bit));
  };
  put(a, d);
  put(b, opposite(d));
}

// A new obstacle can only block, so cells and moves already blocked stay so
// and the rest are tested against it alone. A cell it blocks has all its moves
// inside the move window: each move's capsule holds the cell's footprint.
void GridWorld::blockNear(ObstacleId id) {
  const Aabb2& box = bounds_[id];
  const Window cells = cellsNear(box, footprintRadius_);
  for (int32_t r = cells.r0; r <= cells.r1; ++r) {
    for (int32_t c = cells.c0; c <= cells.c1; ++c) {
      const CellIndex ci = indexOf(r, c);
      if (isFree(ci) && scene_.diskTouches(id, centreOf(r, c))) setFree(ci, false);
    }
  }
  // A move's capsule reaches one cell beyond its start.
  const Window moves = cellsNear(box, footprintRadius_ + spec_.cellSize);
  for (int32_t r = moves.r0; r <= moves.r1; ++r) {
    for (int32_t c = moves.c0; c <= moves.c1; ++c) {
      const CellIndex a = indexOf(r, c);
      for (Dir d : halfDirs_) {
        if (!(moveMask(a) & dirBit(d))) continue;
        const CellIndex b = CellIndex(int64_t(a) + offset_[unsigned(d)]);
        const bool keep = isFree(a) && isFree(b) &&
                          !scene_.capsuleTouches(id, centreOf(r, c), centreOf(r + dirRowStep(d), c + dirColStep(d)));
        if (!keep) setMove(a, d, false);
      }
    }
  }
}

// After a removal only what lay in the removed obstacle's windows can open,
// and it opens when nothing that remains touches it.
void GridWorld::reopenNear(const Aabb2& box) {
  const Window cells = cellsNear(box, footprintRadius_);
  for (int32_t r = cells.r0; r <= cells.r1; ++r) {
    for (int32_t c = cells.c0; c <= cells.c1; ++c) {
      const CellIndex ci = indexOf(r, c);
      if (!isFree(ci) && !scene_.anyDiskContact(centreOf(r, c))) setFree(ci, true);
    }
  }
  const Window moves = cellsNear(box, footprintRadius_ + spec_.cellSize);
  for (int32_t r = moves.r0; r <= moves.r1; ++r) {
    for (int32_t c = moves.c0; c <= moves.c1; ++c) {
      const CellIndex a = indexOf(r, c);
      if (!isFree(a)) continue;
      for (Dir d : halfDirs_) {
        const int32_t nr = r + dirRowStep(d), nc = c + dirColStep(d);
        if (nr > spec_.rows || nc < 1 || nc > spec_.cols || (moveMask(a) & dirBit(d))) continue;
        if (!isFree(indexOf(nr, nc))) continue;
        if (!scene_.anyCapsuleContact(centreOf(r, c), centreOf(nr, nc))) setMove(a, d, true);
      }
    }
  }
}

ObstacleId GridWorld::addObstacle(const Obstacle& o) {
  const auto id = ObstacleId(obstacles_.size());
  const ObstacleShape shape = resolveShape(o, spec_);
  obstacles_.push_back(o);
  bounds_.push_back(shapeBounds(shape));
  alive_.push_back(1);
  scene_.insert(id, shape);
  blockNear(id);
  return id;
}

bool GridWorld::addObstacles(const std::vector<Obstacle>& os, const std::atomic<bool>* cancel) {
  const auto first = ObstacleId(obstacles_.size());
  std::vector<ObstacleShape> shapes;
  shapes.reserve(os.size());
  for (const Obstacle& o : os) {
    shapes.push_back(resolveShape(o, spec_));
    obstacles_.push_back(o);
    bounds_.push_back(shapeBounds(shapes.back()));
    alive_.push_back(1);
  }
  scene_.insertMany(first, shapes);
  for (size_t i = 0; i < os.size(); ++i) {
    if ((i & 1023) == 1023 && cancel && cancel->load(std::memory_order_relaxed)) return false;
    blockNear(ObstacleId(first + i));
  }
  return true;
}

void GridWorld::removeObstacle(ObstacleId id) {
  assert(obstacleAlive(id) && "removing a dead obstacle");
  alive_[id] = 0;
  scene_.erase(id);
  reopenNear(bounds_[id]);
}

void GridWorld::setSlippery(CellIndex c, bool slippery) {
  assert(c < cellCount_);
  const uint64_t bit = uint64_t(1) << (c & 63);
  slippery_[c >> 6] = slippery ? (slippery_[c >> 6] | bit) : (slippery_[c >> 6] & ~bit);
}

std::vector<CellIndex> GridWorld::blockedCells() const {
  std::vector<CellIndex> out;
  for (size_t w = 0; w < words_; ++w) {
    uint64_t blocked = ~free_[w];
    if (w + 1 == words_ && cellCount_ % 64 != 0) blocked &= (uint64_t(1) << (cellCount_ % 64)) - 1;
    for (; blocked != 0; blocked &= blocked - 1) out.push_back(CellIndex(w * 64 + std::countr_zero(blocked)));
  }
  return out;
}

size_t GridWorld::abstractionBytes() const {
  return (2 * words_ + tiles_.tileCount() * size_t(spec_.moves)) * sizeof(uint64_t);
}

std::optional<ObstacleId> GridWorld::footprintCollision(const Eigen::Vector2d& centre) const {
  return scene_.firstDiskContact(centre);
}

bool GridWorld::sweptFree(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  return !scene_.anyCapsuleContact(a, b);
}

size_t GridWorld::freeCellCount() const {
  size_t n = 0;
  for (size_t w = 0; w < words_; ++w) n += size_t(std::popcount(free_[w]));
  return n;
}

}  // namespace btsynth::world
