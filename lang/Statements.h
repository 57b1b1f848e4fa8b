// SPDX-License-Identifier: GPL-3.0-or-later
// The statement keywords of lang/Statements.def as a constexpr table, for
// the tables and compile-time checks built from it.
#pragma once

#include <array>
#include <string_view>

namespace btsynth::lang {

inline constexpr std::array kStatementKeywords = {
#define STATEMENT(KEYWORD, RULE) std::string_view(#KEYWORD),
#include "lang/Statements.def"
};

inline constexpr size_t kStatementCount = kStatementKeywords.size();

}  // namespace btsynth::lang
