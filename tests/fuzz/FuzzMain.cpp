// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer's entry point for one target of FuzzTargets.h, chosen at build
// time by BTSYNTH_FUZZ_TARGET. A failed consistency check traps, which
// libFuzzer reports as a crash with the input saved.
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/FuzzTargets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (!btsynth::fuzz::BTSYNTH_FUZZ_TARGET(data, size)) __builtin_trap();
  return 0;
}
