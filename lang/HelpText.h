// SPDX-License-Identifier: GPL-3.0-or-later
// The text behind `help` and `help TOPIC`: data beside the statements it
// describes. Every keyword of lang/Statements.def has a topic (or an alias
// of one), checked when HelpText.cpp compiles, plus `formulas`, `trace` and
// `cli`.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace btsynth::lang {

// The help for one statement keyword or topic, ending in a newline; nullopt
// when there is no such topic. A few aliases are accepted (`formula`, `ltl`).
std::optional<std::string> helpText(std::string_view topic);

// What bare `help` prints: every statement with a one-line summary, then the
// other topics.
std::string helpIndex();

// Every topic name helpText accepts without aliases, sorted (for completion
// of `help TOPIC` and for tests).
const std::vector<std::string_view>& helpTopics();

}  // namespace btsynth::lang
