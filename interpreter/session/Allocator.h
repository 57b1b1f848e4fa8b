// SPDX-License-Identifier: GPL-3.0-or-later
// How btsynth asks glibc to manage memory, called first thing by every
// program that runs sessions (btsynth, the benchmarks that time them).
//
// By default glibc hands freed blocks at the top of the heap back to the
// kernel once they pass a threshold that adapts to the program: a winning
// region on a 1000×1000 grid allocates and frees a few megabytes, and
// each later one then faults every page in again. A fresh page costs far
// more than the work done in it: 20–25 µs a 4 KB page on the project's
// virtual machine, which made up half of GetWinningRegion's time at
// 1000×1000 (docs/performance.md). So freed memory stays in the heap up to 256 MB and
// only blocks of 32 MB or more (a 10^4×10^4 grid's layers) come straight
// from mmap and go back on free. Setting either value turns glibc's own
// adaptation off, so both are set.
#pragma once

#include <malloc.h>

namespace btsynth::interp {

inline void configureAllocator() {
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
}

}  // namespace btsynth::interp
