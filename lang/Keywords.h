// SPDX-License-Identifier: GPL-3.0-or-later
// The words of the language and the "did you mean" search over them
// (statementKeywords and allKeywords are declared in Parser.h).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace btsynth::lang {

// The candidate a typo most likely meant: the nearest by edit distance
// (a swap of two neighbours counts as one edit), if it is near enough.
std::optional<std::string_view> closestWord(std::string_view word,
                                            const std::vector<std::string_view>& candidates);

// "'word'" for a message; a word longer than a screenful is cut ("'aaa...'"),
// since a name or a number may be 100 000 bytes long.
std::string quoted(std::string_view word);

// "'a'", "'a' or 'b'", "'a', 'b' or 'c'".
std::string quotedList(const std::vector<std::string_view>& words);

}  // namespace btsynth::lang
