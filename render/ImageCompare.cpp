// SPDX-License-Identifier: GPL-3.0-or-later
#include "render/ImageCompare.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace btsynth::render {

CompareResult compareImages(const Image& expected, const Image& actual,
                            const CompareOptions& options) {
  CompareResult result;
  if (expected.width != actual.width || expected.height != actual.height) {
    result.error = "image sizes differ: expected " + std::to_string(expected.width) + "x" +
                   std::to_string(expected.height) + ", got " + std::to_string(actual.width) + "x" +
                   std::to_string(actual.height);
    return result;
  }
  result.pixelCount = static_cast<std::size_t>(expected.width) * expected.height;
  // The epsilon keeps exact products (10000 * 0.001 = 10) from rounding down.
  result.allowedPixels = static_cast<std::size_t>(
      std::floor(static_cast<double>(result.pixelCount) * options.maxDifferingFraction + 1e-9));
  result.diff = Image(expected.width, expected.height);
  for (int y = 0; y < expected.height; ++y) {
    for (int x = 0; x < expected.width; ++x) {
      Rgba e = expected.at(x, y), a = actual.at(x, y);
      int delta = std::max(
          {std::abs(e.r - a.r), std::abs(e.g - a.g), std::abs(e.b - a.b), std::abs(e.a - a.a)});
      result.maxChannelDelta = std::max(result.maxChannelDelta, delta);
      Rgba mark;
      if (delta > options.channelTolerance) {
        ++result.differingPixels;
        mark = {255, 0, 0, 255};
      } else if (delta > 0) {
        mark = {255, 220, 0, 255};
      } else {
        auto luma =
            static_cast<std::uint8_t>(192 + (static_cast<int>(e.r) * 3 + e.g * 6 + e.b) / 10 / 4);
        mark = {luma, luma, luma, 255};
      }
      result.diff.set(x, y, mark);
    }
  }
  result.match = result.differingPixels <= result.allowedPixels;
  return result;
}

std::string describeComparison(const CompareResult& result, const CompareOptions& options) {
  if (!result.error.empty()) return result.error;
  return std::to_string(result.differingPixels) + " of " + std::to_string(result.pixelCount) +
         " pixels differ by more than " + std::to_string(options.channelTolerance) + " (at most " +
         std::to_string(result.allowedPixels) + " may), largest channel difference " +
         std::to_string(result.maxChannelDelta);
}

}  // namespace btsynth::render
