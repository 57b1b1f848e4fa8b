// SPDX-License-Identifier: GPL-3.0-or-later
#include "GoldenImage.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "render/ImageCompare.h"
#include "render/Png.h"

namespace btsynth::render::testing {

std::string goldenPath(const std::string& name, const std::string& suffix, const std::string& dir) {
  return dir + "/" + name + suffix;
}

namespace {

// "wrote X" or why not, for the failure message.
std::string keep(const std::string& path, const Image& image) {
  PngWriteResult w = writePng(path, image);
  return w.ok ? "wrote " + path : w.error;
}

}  // namespace

::testing::AssertionResult matchesGolden(const Image& image, const std::string& name,
                                         const std::string& dir) {
  std::string golden = goldenPath(name, ".png", dir),
              received = goldenPath(name, ".received.png", dir),
              diff = goldenPath(name, ".diff.png", dir);
  const char* update = std::getenv("UPDATE_GOLDEN");
  if (update && std::strcmp(update, "1") == 0) {
    PngWriteResult w = writePng(golden, image);
    if (!w.ok) return ::testing::AssertionFailure() << w.error;
    std::remove(received.c_str());
    std::remove(diff.c_str());
    std::printf("UPDATE_GOLDEN=1: rewrote %s\n", golden.c_str());
    return ::testing::AssertionSuccess();
  }
  PngReadResult expected = readPng(golden);
  if (!expected.ok) {
    return ::testing::AssertionFailure() << expected.error << "; " << keep(received, image)
                                         << " (run with UPDATE_GOLDEN=1 to accept it)";
  }
  CompareResult cmp = compareImages(expected.image, image);
  if (cmp.match) {
    std::remove(received.c_str());
    std::remove(diff.c_str());
    return ::testing::AssertionSuccess();
  }
  std::string kept = keep(received, image);
  if (cmp.error.empty()) kept += "; " + keep(diff, cmp.diff);
  return ::testing::AssertionFailure() << name << ": " << describeComparison(cmp) << "; " << kept
                                       << " (UPDATE_GOLDEN=1 accepts the new image)";
}

}  // namespace btsynth::render::testing
