// SPDX-License-Identifier: GPL-3.0-or-later
// The text behind `help` and `help TOPIC`: data, not code, so that the
// interpreter core can print it without linking the prompt (target
// btsynth_help has no dependencies). Every statement of the language has a
// topic, plus `formulas`, `trace` and `cli`.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace btsynth::cli {

// The help for one statement keyword or topic, ending in a newline; nullopt
// when there is no such topic. A few aliases are accepted (`formula`, `ltl`).
std::optional<std::string> helpText(std::string_view topic);

// What bare `help` prints: every statement with a one-line summary, then the
// other topics.
std::string helpIndex();

// Every topic name helpText accepts without aliases, sorted (for completion
// of `help TOPIC` and for tests).
const std::vector<std::string_view>& helpTopics();

}  // namespace btsynth::cli
