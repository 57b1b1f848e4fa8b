// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include "render/ImageCompare.h"

namespace btsynth::render {
namespace {

// 100 x 100 = 10 000 pixels: 0.1 % is exactly 10.
Image grey() { return Image(100, 100, {100, 100, 100, 255}); }

void bump(Image& img, int count, int delta) {
  for (int i = 0; i < count; ++i) {
    Rgba c = img.at(i, i);
    c.g = std::uint8_t(c.g + delta);
    img.set(i, i, c);
  }
}

TEST(ImageCompare, IdenticalImagesMatch) {
  CompareResult r = compareImages(grey(), grey());
  EXPECT_TRUE(r.match);
  EXPECT_EQ(r.differingPixels, 0u);
  EXPECT_EQ(r.pixelCount, 10000u);
  EXPECT_EQ(r.allowedPixels, 10u);
  EXPECT_EQ(r.maxChannelDelta, 0);
}

TEST(ImageCompare, DeltaOfTwoEverywhereIsEqual) {
  Image a = grey();
  for (std::size_t i = 0; i < a.rgba.size(); i += 4) a.rgba[i] += 2, a.rgba[i + 2] -= 2;
  CompareResult r = compareImages(grey(), a);
  EXPECT_TRUE(r.match);
  EXPECT_EQ(r.differingPixels, 0u);
  EXPECT_EQ(r.maxChannelDelta, 2);
  EXPECT_EQ(r.diff.at(50, 50), (Rgba{255, 220, 0, 255}));  // within tolerance: yellow
}

TEST(ImageCompare, DeltaOfThreeCountsAsDifferent) {
  Image a = grey();
  bump(a, 1, 3);
  CompareResult r = compareImages(grey(), a);
  EXPECT_EQ(r.differingPixels, 1u);
  EXPECT_EQ(r.maxChannelDelta, 3);
  EXPECT_TRUE(r.match);  // one pixel is within the 0.1 %
  EXPECT_EQ(r.diff.at(0, 0), (Rgba{255, 0, 0, 255}));
  EXPECT_EQ(r.diff.at(1, 0).r, r.diff.at(1, 0).g);  // untouched: grey
}

TEST(ImageCompare, TenDifferingPixelsOfTenThousandMatch) {
  Image a = grey();
  bump(a, 10, 3);
  CompareResult r = compareImages(grey(), a);
  EXPECT_EQ(r.differingPixels, 10u);
  EXPECT_TRUE(r.match);
}

TEST(ImageCompare, ElevenDifferingPixelsOfTenThousandDoNot) {
  Image a = grey();
  bump(a, 11, 3);
  CompareResult r = compareImages(grey(), a);
  EXPECT_EQ(r.differingPixels, 11u);
  EXPECT_FALSE(r.match);
  EXPECT_EQ(describeComparison(r),
            "11 of 10000 pixels differ by more than 2 (at most 10 may), largest channel "
            "difference 3");
}

TEST(ImageCompare, AlphaIsComparedToo) {
  Image a = grey();
  a.set(5, 5, {100, 100, 100, 0});
  CompareResult r = compareImages(grey(), a);
  EXPECT_EQ(r.differingPixels, 1u);
  EXPECT_EQ(r.maxChannelDelta, 255);
}

TEST(ImageCompare, SizeMismatchIsAnError) {
  CompareResult r = compareImages(grey(), Image(100, 99));
  EXPECT_FALSE(r.match);
  EXPECT_EQ(r.error, "image sizes differ: expected 100x100, got 100x99");
  EXPECT_EQ(describeComparison(r), r.error);
}

TEST(ImageCompare, ToleranceAndFractionAreOptions) {
  Image a = grey();
  bump(a, 2, 5);
  CompareOptions strict{4, 0.0001};  // one pixel of 10 000
  CompareResult r = compareImages(grey(), a, strict);
  EXPECT_EQ(r.allowedPixels, 1u);
  EXPECT_EQ(r.differingPixels, 2u);
  EXPECT_FALSE(r.match);
  CompareOptions loose{5, 0.0001};
  EXPECT_TRUE(compareImages(grey(), a, loose).match);
}

}  // namespace
}  // namespace btsynth::render
