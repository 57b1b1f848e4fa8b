// SPDX-License-Identifier: GPL-3.0-or-later
// The parser: source text in, statements and diagnostics out. It never throws
// on user input; it resynchronises at statement boundaries so that one file
// reports several independent errors and no cascades.
#pragma once

#include <string_view>
#include <vector>

#include "lang/Ast.h"
#include "lang/Diagnostic.h"

namespace btsynth::lang {

// Limits that keep hostile input from hurting (docs/language.md, Limits).
struct ParseLimits {
  uint32_t maxNesting = 256;       // parentheses / unary operators in a formula
  uint64_t maxNumberMagnitude = 1'000'000'000;  // integers and reals, in absolute value
  uint32_t maxFormulaSize = 4096;  // atoms and operators in one formula (later passes recurse)
  uint32_t maxErrors = 20;         // then one "too many errors" and the parser stops
};

struct ParseResult {
  std::vector<Statement> statements;   // only statements that parsed cleanly
  Diagnostics diagnostics;
  // The text ended inside a construct (open parenthesis or brace, after a
  // binary operator or a comma, inside a string): the prompt asks for more.
  bool incomplete = false;
};

ParseResult parse(const SourceBuffer& source, const ParseLimits& limits = {});

// Parses one formula (e.g. the `formula` field of a trace's mission line).
struct FormulaParseResult {
  FormulaPtr formula;                  // null on error
  Diagnostics diagnostics;
};
FormulaParseResult parseFormula(const SourceBuffer& source, const ParseLimits& limits = {});

// The statement keywords, for completion and help.
const std::vector<std::string_view>& statementKeywords();
// Every keyword (statement keywords and option words such as `by`, `cell`).
const std::vector<std::string_view>& allKeywords();

}  // namespace btsynth::lang
