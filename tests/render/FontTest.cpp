// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include "render/Font.h"

namespace btsynth::render {
namespace {

std::string rows(const Glyph& g) {
  std::string out;
  for (int y = 0; y < kGlyphHeight; ++y) {
    for (int x = 0; x < kGlyphWidth; ++x) out += glyphPixel(g, x, y) ? '#' : '.';
    out += '\n';
  }
  return out;
}

TEST(Font, CapitalAIsAnArch) {
  EXPECT_EQ(rows(glyphFor(U'A')),
            ".###.\n"
            "#...#\n"
            "#...#\n"
            "#...#\n"
            "#####\n"
            "#...#\n"
            "#...#\n");
}

TEST(Font, DigitsAreDistinct) {
  for (char32_t a = U'0'; a <= U'9'; ++a)
    for (char32_t b = a + 1; b <= U'9'; ++b) EXPECT_NE(glyphFor(a), glyphFor(b));
}

TEST(Font, EveryPrintableAsciiButSpaceHasInk) {
  for (char32_t c = 0x21; c <= 0x7E; ++c) {
    const Glyph& g = glyphFor(c);
    EXPECT_TRUE(g[0] | g[1] | g[2] | g[3] | g[4]) << "code point " << int(c);
  }
  const Glyph& space = glyphFor(U' ');
  EXPECT_EQ(space[0] | space[1] | space[2] | space[3] | space[4], 0);
}

TEST(Font, GammaHasItsOwnGlyphAndUnknownsShowAsQuestionMark) {
  EXPECT_EQ(rows(glyphFor(U'\u0393')),
            "#####\n"
            "#...#\n"
            "#....\n"
            "#....\n"
            "#....\n"
            "#....\n"
            "#....\n");
  EXPECT_EQ(glyphFor(U'\u00E9'), glyphFor(U'?'));
  EXPECT_EQ(glyphFor(U'\n'), glyphFor(U'?'));
}

TEST(Font, DecodesUtf8AndReplacesMalformedBytes) {
  EXPECT_EQ(decodeUtf8("a\u0393b"), (std::u32string{U'a', U'\u0393', U'b'}));
  EXPECT_EQ(decodeUtf8("\xCE"), (std::u32string{U'\uFFFD'}));         // cut short
  EXPECT_EQ(decodeUtf8("\x80x"), (std::u32string{U'\uFFFD', U'x'}));  // stray continuation
}

TEST(Font, TextWidthCountsGlyphsNotBytes) {
  EXPECT_EQ(textWidth("", 2), 0);
  EXPECT_EQ(textWidth("R", 1), 5);
  EXPECT_EQ(textWidth("RZ1", 1), 17);
  EXPECT_EQ(textWidth("RZ1", 3), 51);
  EXPECT_EQ(textWidth("\u03930", 1), 11);
  EXPECT_EQ(textHeight(2), 14);
}

}  // namespace
}  // namespace btsynth::render
