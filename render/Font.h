// SPDX-License-Identifier: GPL-3.0-or-later
// A built-in 5x7 bitmap font, so labels need no font library and look the same
// everywhere. It covers printable ASCII plus the few Greek letters the product
// prints (Γ for winning-set layers, φ, ψ); anything else shows as '?'.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace btsynth::render {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 7;
inline constexpr int kGlyphAdvance = 6;  // one blank column between glyphs

// Five columns, left to right; bit 0 of each is the top row.
using Glyph = std::array<std::uint8_t, kGlyphWidth>;

const Glyph& glyphFor(char32_t codepoint);
bool glyphPixel(const Glyph& glyph, int x, int y);

// UTF-8 to code points; a malformed byte becomes U+FFFD (drawn as '?').
std::u32string decodeUtf8(std::string_view text);

// Pixel width of a line of text drawn at `scale` pixels per font pixel,
// without the trailing blank column.
int textWidth(std::string_view utf8, int scale);
inline int textHeight(int scale) { return kGlyphHeight * scale; }

}  // namespace btsynth::render
