// SPDX-License-Identifier: GPL-3.0-or-later
// Compares a rendered image against a golden one. Software rasterisers differ
// by a unit here and there between Mesa releases, so a pixel counts as
// different only when some channel is off by more than the tolerance, and the
// images match while at most a small fraction of pixels differ.
#pragma once

#include <cstddef>
#include <string>

#include "render/Image.h"

namespace btsynth::render {

struct CompareOptions {
  int channelTolerance = 2;             // |expected - actual| <= 2 is equal
  double maxDifferingFraction = 0.001;  // at most 0.1 % of pixels may differ
};

struct CompareResult {
  bool match = false;
  std::string error;  // set when the sizes differ
  std::size_t differingPixels = 0;
  std::size_t allowedPixels = 0;  // floor(pixels * maxDifferingFraction)
  std::size_t pixelCount = 0;
  int maxChannelDelta = 0;
  // Same size as the inputs: differing pixels red, pixels off by no more than
  // the tolerance yellow, equal pixels a faded grey copy of the expected image.
  Image diff;
};

CompareResult compareImages(const Image& expected, const Image& actual,
                            const CompareOptions& options = {});

// One line for a test failure: "12 of 10000 pixels differ by more than 2
// (at most 10 may), largest channel difference 40".
std::string describeComparison(const CompareResult& result, const CompareOptions& options = {});

}  // namespace btsynth::render
