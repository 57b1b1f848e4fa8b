// SPDX-License-Identifier: GPL-3.0-or-later
// When diagnostics are coloured.
#include "interpreter/cli/Colour.h"

#include <gtest/gtest.h>
#include <unistd.h>

namespace btsynth::cli {
namespace {

TEST(Colour, OnlyATerminalWithoutNoColor) {
  EXPECT_TRUE(useColour(true, nullptr, "xterm"));
  EXPECT_TRUE(useColour(true, nullptr, nullptr));
  EXPECT_TRUE(useColour(true, "", "xterm"));      // no-color.org: empty means unset
  EXPECT_FALSE(useColour(true, "1", "xterm"));
  EXPECT_FALSE(useColour(true, "0", "xterm"));    // any non-empty value
  EXPECT_FALSE(useColour(true, nullptr, "dumb"));
  EXPECT_FALSE(useColour(false, nullptr, "xterm"));
}

TEST(Colour, APipeIsNeverColoured) {
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  EXPECT_FALSE(useColour(fds[1]));
  close(fds[0]);
  close(fds[1]);
}

}  // namespace
}  // namespace btsynth::cli
