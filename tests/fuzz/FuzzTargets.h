// SPDX-License-Identifier: GPL-3.0-or-later
// The bodies of the libFuzzer targets, as plain functions, so that the
// regression inputs and the seed corpora also run in the ordinary test suite
// (tests/robustness/FuzzRegressionTest.cpp) without libFuzzer. Each returns
// false when one of its own consistency checks fails; a crash, leak or
// sanitizer report is a failure by itself.
#pragma once

#include <cstddef>
#include <cstdint>

namespace btsynth::fuzz {

// The lexer and parser, both modes, and the diagnostic printer.
bool fuzzParser(const uint8_t* data, size_t size);
// A whole session on a script with small limits (no file system access).
bool fuzzInterpreter(const uint8_t* data, size_t size);
// The trace checker on arbitrary text.
bool fuzzTraceCheck(const uint8_t* data, size_t size);

}  // namespace btsynth::fuzz
