// SPDX-License-Identifier: GPL-3.0-or-later
// The golden helper itself, in a scratch folder: what it leaves behind for a
// person to look at, and how UPDATE_GOLDEN rewrites.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>

#include "GoldenImage.h"
#include "render/Png.h"

namespace btsynth::render::testing {
namespace {

bool exists(const std::string& path) { return access(path.c_str(), F_OK) == 0; }

class GoldenImage : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::testing::TempDir() + "btsynth_golden_" + std::to_string(getpid());
    mkdir(dir_.c_str(), 0755);
    unsetenv("UPDATE_GOLDEN");
  }
  void TearDown() override {
    unsetenv("UPDATE_GOLDEN");
    for (const char* suffix : {".png", ".received.png", ".diff.png"})
      std::remove(goldenPath("g", suffix, dir_).c_str());
    rmdir(dir_.c_str());
  }
  std::string dir_;
};

TEST_F(GoldenImage, MissingGoldenFailsAndKeepsTheReceivedImage) {
  Image img(8, 8, {10, 20, 30, 255});
  ::testing::AssertionResult r = matchesGolden(img, "g", dir_);
  EXPECT_FALSE(r);
  EXPECT_EQ(std::string(r.message()), "cannot read '" + goldenPath("g", ".png", dir_) +
                                          "': No such file or directory; wrote " +
                                          goldenPath("g", ".received.png", dir_) +
                                          " (run with UPDATE_GOLDEN=1 to accept it)");
  EXPECT_TRUE(exists(goldenPath("g", ".received.png", dir_)));
}

TEST_F(GoldenImage, UpdateWritesTheGoldenThenItMatches) {
  Image img(8, 8, {10, 20, 30, 255});
  setenv("UPDATE_GOLDEN", "1", 1);
  EXPECT_TRUE(matchesGolden(img, "g", dir_));
  unsetenv("UPDATE_GOLDEN");
  PngReadResult golden = readPng(goldenPath("g", ".png", dir_));
  ASSERT_TRUE(golden.ok) << golden.error;
  EXPECT_TRUE(golden.image == img);
  EXPECT_TRUE(matchesGolden(img, "g", dir_));
}

TEST_F(GoldenImage, MismatchLeavesReceivedAndDiffUntilItMatchesAgain) {
  Image img(8, 8, {10, 20, 30, 255});
  ASSERT_TRUE(writePng(goldenPath("g", ".png", dir_), img).ok);
  Image changed = img;
  changed.set(3, 4, {200, 20, 30, 255});  // 1 of 64 pixels is over 0.1 %
  ::testing::AssertionResult r = matchesGolden(changed, "g", dir_);
  EXPECT_FALSE(r);
  EXPECT_EQ(std::string(r.message()),
            "g: 1 of 64 pixels differ by more than 2 (at most 0 may), largest channel difference "
            "190; wrote " +
                goldenPath("g", ".received.png", dir_) + "; wrote " +
                goldenPath("g", ".diff.png", dir_) + " (UPDATE_GOLDEN=1 accepts the new image)");
  PngReadResult diff = readPng(goldenPath("g", ".diff.png", dir_));
  ASSERT_TRUE(diff.ok) << diff.error;
  EXPECT_EQ(diff.image.at(3, 4), (Rgba{255, 0, 0, 255}));
  PngReadResult received = readPng(goldenPath("g", ".received.png", dir_));
  ASSERT_TRUE(received.ok) << received.error;
  EXPECT_TRUE(received.image == changed);

  EXPECT_TRUE(matchesGolden(img, "g", dir_));  // fixed: the leftovers go
  EXPECT_FALSE(exists(goldenPath("g", ".received.png", dir_)));
  EXPECT_FALSE(exists(goldenPath("g", ".diff.png", dir_)));
}

}  // namespace
}  // namespace btsynth::render::testing
