// SPDX-License-Identifier: GPL-3.0-or-later
// A set of cells as a bitset: a 10^8-cell grid's set costs 12.5 MB (in
// huge pages, world/LargeArray.h), and intersections run a word (64 cells)
// at a time.
#pragma once

#include <bit>
#include <cstdint>
#include <vector>

#include "interpreter/model/CellSet.h"
#include "world/LargeArray.h"

namespace btsynth::interp {

class CellBits {
 public:
  CellBits() = default;
  explicit CellBits(size_t n, bool value = false)
      : n_(n), w_((n + 63) / 64, value ? ~uint64_t{0} : 0) { trim(); }

  size_t size() const { return n_; }
  bool test(CellIndex c) const { return (w_[c >> 6] >> (c & 63)) & 1; }
  void set(CellIndex c) { w_[c >> 6] |= uint64_t{1} << (c & 63); }
  void reset(CellIndex c) { w_[c >> 6] &= ~(uint64_t{1} << (c & 63)); }
  size_t count() const {
    size_t k = 0;
    for (uint64_t w : w_) k += std::popcount(w);
    return k;
  }
  bool any() const {
    for (uint64_t w : w_) if (w) return true;
    return false;
  }
  // Every cell of this set is in `o` (same size).
  bool subsetOf(const CellBits& o) const {
    for (size_t i = 0; i < w_.size(); ++i)
      if (w_[i] & ~o.w_[i]) return false;
    return true;
  }
  CellBits& operator&=(const CellBits& o) {
    for (size_t i = 0; i < w_.size(); ++i) w_[i] &= o.w_[i];
    return *this;
  }
  CellBits& operator|=(const CellBits& o) {
    for (size_t i = 0; i < w_.size(); ++i) w_[i] |= o.w_[i];
    return *this;
  }
  CellBits& subtract(const CellBits& o) {
    for (size_t i = 0; i < w_.size(); ++i) w_[i] &= ~o.w_[i];
    return *this;
  }
  bool containsAll(const CellSet& s) const {
    for (CellIndex c : s) if (!test(c)) return false;
    return true;
  }
  CellSet toCellSet() const {
    std::vector<CellIndex> out;
    forEach([&](CellIndex c) { out.push_back(c); });
    return CellSet(std::move(out));
  }
  static CellBits fromCellSet(size_t n, const CellSet& s) {
    CellBits b(n);
    for (CellIndex c : s) b.set(c);
    return b;
  }
  template <class F> void forEach(F&& f) const {
    for (size_t i = 0; i < w_.size(); ++i) {
      uint64_t w = w_[i];
      while (w) {
        f(static_cast<CellIndex>(i * 64 + std::countr_zero(w)));
        w &= w - 1;
      }
    }
  }
  using Words = world::LargeVector<uint64_t>;
  const Words& words() const { return w_; }
  Words& words() { return w_; }
  friend bool operator==(const CellBits&, const CellBits&) = default;

 private:
  void trim() {
    if (n_ % 64 && !w_.empty()) w_.back() &= (uint64_t{1} << (n_ % 64)) - 1;
  }
  size_t n_ = 0;
  Words w_;
};

}  // namespace btsynth::interp
