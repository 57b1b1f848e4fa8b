// SPDX-License-Identifier: GPL-3.0-or-later
#include "tests/fuzz/FuzzTargets.h"

#include <ostream>
#include <streambuf>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>

#include "interpreter/check/Trace.h"
#include "interpreter/check/TraceCheck.h"
#include "interpreter/session/Session.h"
#include "lang/Diagnostic.h"
#include "lang/Lexer.h"
#include "lang/Parser.h"
#include "lang/Source.h"

namespace btsynth::fuzz {

namespace {

// Discards output without the cost of keeping it.
class NullBuf final : public std::streambuf {
 protected:
  int overflow(int c) override { return traits_type::not_eof(c); }
  std::streamsize xsputn(const char*, std::streamsize n) override { return n; }
};

// A fuzzer must not write or read where an input says.
bool touchesFiles(const lang::ParseResult& parsed) {
  for (const auto& s : parsed.statements) {
    bool files = std::visit(
        [](const auto& body) {
          using T = std::decay_t<decltype(body)>;
          return std::is_same_v<T, lang::LoadStmt> || std::is_same_v<T, lang::ExportStmt> || std::is_same_v<T, lang::SaveStmt> ||
                 std::is_same_v<T, lang::SnapshotStmt>;
        },
        s.body);
    if (files) return true;
  }
  return false;
}

}  // namespace

bool fuzzParser(const uint8_t* data, size_t size) {
  lang::SourceBuffer source("<fuzz>", std::string(reinterpret_cast<const char*>(data), size));
  lang::ParseResult script = lang::parse(source);
  lang::DiagnosticStyle plain, colour;
  colour.colour = true;
  for (const auto& d : script.diagnostics) {
    (void)lang::formatDiagnostic(d, source, plain);
    (void)lang::formatDiagnostic(d, source, colour);
  }
  // The trace checker parses a mission's formula this way.
  lang::FormulaParseResult formula = lang::parseFormula(source);
  for (const auto& d : formula.diagnostics) (void)lang::formatDiagnostic(d, source, plain);
  // Error recovery restarts the raw lexer mid-statement, in either mode.
  lang::ParseLimits limits;
  (void)lang::lex(source, limits, lang::LexMode::Script);
  (void)lang::lex(source, limits, lang::LexMode::Formula);
  // No formula without a reason why not.
  return formula.formula != nullptr || !formula.diagnostics.empty();
}

// The input is split at blank lines into chunks, each fed to runSource as
// the prompt feeds successive inputs: an error in one chunk does not stop
// the next. Limits: a 10^4-cell grid and 2000 ticks a run, so that one input
// costs milliseconds.
bool fuzzInterpreter(const uint8_t* data, size_t size) {
  if (size > 64 * 1024) return true;   // bigger inputs only test the parser's speed
  static NullBuf buf;
  static std::ostream null(&buf);
  interp::SessionOptions options;
  options.limits.maxCells = 10'000;
  options.limits.maxObstacleCells = 10'000;
  options.limits.maxRegionCells = 10'000;
  options.limits.tickCap = 2'000;
  interp::Session session(options, null, null);

  std::string_view text(reinterpret_cast<const char*>(data), size);
  int chunk = 0;
  while (!text.empty()) {
    const size_t end = text.find("\n\n");
    const std::string_view piece = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view() : text.substr(end + 2);
    lang::SourceBuffer source("<fuzz:" + std::to_string(++chunk) + ">", std::string(piece));
    if (touchesFiles(lang::parse(source))) continue;
    (void)session.inputIncomplete(piece);
    if (session.runSource(source) == lang::RunStatus::Quit) break;
  }
  (void)session.completions("");
  // The oracle: the independent checker accepts the whole trace (no
  // violated run, no grid rule broken, no failure without a change behind
  // it), whatever the input declared, changed or removed.
  check::TraceCheckResult checked = check::checkTrace(check::parseTraceLines(session.traceLines()), "<fuzz>");
  return checked.ok;
}

bool fuzzTraceCheck(const uint8_t* data, size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  check::TraceParseResult parsed = check::parseTraceText(text);
  check::TraceCheckResult all = check::checkTrace(parsed, "<fuzz>");
  // `check NAME` looks at one mission's latest run, with and without the grid.
  for (const auto& run : all.runs) {
    check::CheckRequest r;
    r.mission = run.mission;
    (void)check::checkMission(parsed.events, r).text();
    r.gridRules = false;
    (void)check::checkMission(parsed.events, r).text();
  }
  (void)check::checkMission(parsed.events, "no such mission").text();
  return parsed.errors.empty() || !all.ok;   // a malformed line never passes
}

}  // namespace btsynth::fuzz
