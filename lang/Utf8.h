// SPDX-License-Identifier: GPL-3.0-or-later
// UTF-8 decoding for the lexer (which rejects malformed text) and the
// diagnostic printer (which must not echo malformed bytes to a terminal).
#pragma once

#include <cstddef>
#include <string_view>

namespace btsynth::lang {

struct Utf8Char {
  char32_t codePoint = 0;
  size_t length = 0;       // 0: not well-formed UTF-8 at this byte
};

// Decodes the sequence starting at s[i] (i < s.size()). Overlong forms,
// surrogates, code points past U+10FFFF and truncated sequences are rejected.
Utf8Char decodeUtf8(std::string_view s, size_t i);

}  // namespace btsynth::lang
