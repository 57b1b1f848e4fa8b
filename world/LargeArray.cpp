// SPDX-License-Identifier: GPL-3.0-or-later
#include "world/LargeArray.h"

#include <sys/mman.h>

#include <cassert>
#include <cstdint>

namespace btsynth::world {

namespace {
size_t roundUp(size_t bytes) { return (bytes + kLargeBlockBytes - 1) / kLargeBlockBytes * kLargeBlockBytes; }
}  // namespace

void* allocateLarge(size_t bytes) {
  const size_t len = roundUp(bytes);
  // Map one block more and cut it down to a 2 MB aligned range: a huge
  // page needs one.
  void* raw = ::mmap(nullptr, len + kLargeBlockBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  const auto start = reinterpret_cast<uintptr_t>(raw);
  const uintptr_t aligned = (start + kLargeBlockBytes - 1) & ~uintptr_t(kLargeBlockBytes - 1);
  if (aligned > start) ::munmap(raw, aligned - start);
  const uintptr_t end = start + len + kLargeBlockBytes;
  if (end > aligned + len) ::munmap(reinterpret_cast<void*>(aligned + len), end - (aligned + len));
  void* p = reinterpret_cast<void*>(aligned);
  // Only a hint: without THP the block is ordinary memory.
  (void)::madvise(p, len, MADV_HUGEPAGE);
  return p;
}

void freeLarge(void* p, size_t bytes) {
  if (!p) return;
  [[maybe_unused]] const int rc = ::munmap(p, roundUp(bytes));
  assert(rc == 0);
}

}  // namespace btsynth::world
