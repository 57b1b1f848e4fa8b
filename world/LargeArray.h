// SPDX-License-Identifier: GPL-3.0-or-later
// Where grid-sized arrays live: the world's bitsets and move planes, the
// solver's sets and Γ layers. Blocks of 2 MB or more come straight from
// mmap, 2 MB aligned, with transparent huge pages asked for
// (madvise(MADV_HUGEPAGE); Debian's default THP mode is `madvise`). The
// first touch of a 4 KB page costs 20–25 µs on the project's virtual
// machine, so a 10^4×10^4 grid's 100 MB of layers would spend 0.6 s in
// page faults alone; in 2 MB pages they cost about 0.3 µs a 4 KB
// (docs/performance.md). Smaller blocks, and systems without THP, get
// ordinary memory.
#pragma once

#include <cstddef>
#include <new>
#include <vector>

namespace btsynth::world {

inline constexpr size_t kLargeBlockBytes = size_t{2} << 20;

// Zeroed, 2 MB aligned, `bytes` rounded up to 2 MB; throws std::bad_alloc.
void* allocateLarge(size_t bytes);
void freeLarge(void* p, size_t bytes);

template <class T>
struct LargeArrayAllocator {
  using value_type = T;
  LargeArrayAllocator() = default;
  template <class U> LargeArrayAllocator(const LargeArrayAllocator<U>&) noexcept {}

  T* allocate(size_t n) {
    const size_t bytes = n * sizeof(T);
    if (bytes < kLargeBlockBytes) return static_cast<T*>(::operator new(bytes));
    return static_cast<T*>(allocateLarge(bytes));
  }
  void deallocate(T* p, size_t n) noexcept {
    const size_t bytes = n * sizeof(T);
    if (bytes < kLargeBlockBytes) ::operator delete(p);
    else freeLarge(p, bytes);
  }
  template <class U> friend bool operator==(const LargeArrayAllocator&, const LargeArrayAllocator<U>&) { return true; }
};

template <class T>
using LargeVector = std::vector<T, LargeArrayAllocator<T>>;

}  // namespace btsynth::world
