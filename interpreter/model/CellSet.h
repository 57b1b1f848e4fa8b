// SPDX-License-Identifier: GPL-3.0-or-later
// A set of grid cells, kept sorted and unique so that printing, hashing and
// comparing are deterministic and membership is a binary search.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

namespace btsynth::interp {

using CellIndex = uint32_t;

class CellSet {
 public:
  CellSet() = default;
  explicit CellSet(std::vector<CellIndex> cells) : cells_(std::move(cells)) { normalise(); }
  static CellSet single(CellIndex c) { return CellSet(std::vector<CellIndex>{c}); }

  bool contains(CellIndex c) const { return std::binary_search(cells_.begin(), cells_.end(), c); }
  bool empty() const { return cells_.empty(); }
  size_t size() const { return cells_.size(); }
  const std::vector<CellIndex>& cells() const { return cells_; }
  auto begin() const { return cells_.begin(); }
  auto end() const { return cells_.end(); }

  bool subsetOf(const CellSet& o) const {
    return std::includes(o.cells_.begin(), o.cells_.end(), cells_.begin(), cells_.end());
  }
  bool disjointFrom(const CellSet& o) const {
    auto a = cells_.begin(), b = o.cells_.begin();
    while (a != cells_.end() && b != o.cells_.end()) {
      if (*a == *b) return false;
      if (*a < *b) ++a; else ++b;
    }
    return true;
  }
  CellSet intersect(const CellSet& o) const {
    std::vector<CellIndex> out;
    std::set_intersection(cells_.begin(), cells_.end(), o.cells_.begin(), o.cells_.end(),
                          std::back_inserter(out));
    CellSet r; r.cells_ = std::move(out); return r;
  }
  CellSet unite(const CellSet& o) const {
    std::vector<CellIndex> out;
    std::set_union(cells_.begin(), cells_.end(), o.cells_.begin(), o.cells_.end(),
                   std::back_inserter(out));
    CellSet r; r.cells_ = std::move(out); return r;
  }
  void insert(CellIndex c) {
    auto it = std::lower_bound(cells_.begin(), cells_.end(), c);
    if (it == cells_.end() || *it != c) cells_.insert(it, c);
  }
  friend bool operator==(const CellSet&, const CellSet&) = default;

 private:
  void normalise() {
    std::sort(cells_.begin(), cells_.end());
    cells_.erase(std::unique(cells_.begin(), cells_.end()), cells_.end());
  }
  std::vector<CellIndex> cells_;
};

}  // namespace btsynth::interp
