// SPDX-License-Identifier: GPL-3.0-or-later
// Golden-image checks against tests/golden/render/<name>.png. A mismatch leaves
// <name>.received.png and <name>.diff.png beside the golden for a person to
// look at; UPDATE_GOLDEN=1 in the environment rewrites the golden instead.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "render/Image.h"

namespace btsynth::render::testing {

// `dir` is the golden folder; only the helper's own tests pass another.
std::string goldenPath(const std::string& name, const std::string& suffix = ".png",
                       const std::string& dir = BTSYNTH_GOLDEN_DIR);

::testing::AssertionResult matchesGolden(const Image& image, const std::string& name,
                                         const std::string& dir = BTSYNTH_GOLDEN_DIR);

}  // namespace btsynth::render::testing
