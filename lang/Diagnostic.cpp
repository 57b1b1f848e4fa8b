// SPDX-License-Identifier: GPL-3.0-or-later
#include "lang/Diagnostic.h"

#include <algorithm>

#include "lang/Utf8.h"

namespace btsynth::lang {

Diagnostic Diagnostic::error(SourceRange range, std::string message) {
  return {Severity::Error, range, std::move(message), {}};
}

Diagnostic Diagnostic::note(SourceRange range, std::string message) {
  return {Severity::Note, range, std::move(message), {}};
}

Diagnostic& Diagnostic::withNote(SourceRange range, std::string message) {
  notes.push_back(note(range, std::move(message)));
  return *this;
}

namespace {

// Lines longer than this are cut around the caret, so that a minified or
// binary file does not flood the terminal.
constexpr size_t kMaxShownBytes = 200;
constexpr size_t kShownBeforeCaret = 60;

bool startsCodePoint(std::string_view s, size_t i) {
  return i >= s.size() || (static_cast<unsigned char>(s[i]) & 0xC0) != 0x80;
}

bool printable(const Utf8Char& ch) {
  if (ch.length == 0) return false;
  char32_t c = ch.codePoint;
  return c == '\t' || (c >= 0x20 && c != 0x7F && !(c >= 0x80 && c < 0xA0));
}

struct Excerpt {
  std::string line;
  std::string marks;
};

// The quoted line and the caret line under it. One mark per code point, and
// tabs copied as tabs, so the caret lines up whatever the terminal's tab
// width; bytes that would garble a terminal are shown as '?'.
Excerpt excerpt(std::string_view line, const SourceRange& range) {
  size_t caret = std::min<size_t>(range.begin.col - 1, line.size());
  size_t last = caret;   // inclusive end of the '~' run
  if (range.end.line == range.begin.line && range.end.col > range.begin.col)
    last = range.end.col - 1;
  else if (range.end.line > range.begin.line && !line.empty())
    last = line.size() - 1;   // a range over several lines: underline to the line's end

  size_t from = 0, to = line.size();
  if (line.size() > kMaxShownBytes) {
    from = caret > kShownBeforeCaret ? caret - kShownBeforeCaret : 0;
    while (from > 0 && !startsCodePoint(line, from)) --from;
    to = std::min(line.size(), from + kMaxShownBytes);
    while (to < line.size() && !startsCodePoint(line, to)) ++to;
  }

  Excerpt ex;
  if (from > 0) {
    ex.line += "...";
    ex.marks += "   ";
  }
  for (size_t i = from; i < to;) {
    Utf8Char ch = decodeUtf8(line, i);
    size_t n = ch.length ? ch.length : 1;
    if (printable(ch))
      ex.line.append(line.substr(i, n));
    else
      ex.line += '?';
    if (i + n <= caret)
      ex.marks += (ch.length && ch.codePoint == '\t') ? '\t' : ' ';
    else if (i <= caret)
      ex.marks += '^';
    else if (i <= last)
      ex.marks += '~';
    i += n;
  }
  if (to < line.size()) ex.line += "...";
  if (caret >= to) ex.marks += '^';   // just past the end of the line
  return ex;
}

constexpr const char* kReset = "\033[0m";
constexpr const char* kBold = "\033[1m";
constexpr const char* kGreen = "\033[1;32m";

void render(const Diagnostic& d, const SourceBuffer& source, const DiagnosticStyle& style,
            std::string& out) {
  const char* word = "error";
  const char* colour = "\033[1;31m";
  if (d.severity == Severity::Warning) word = "warning", colour = "\033[1;35m";
  if (d.severity == Severity::Note) word = "note", colour = "\033[1;36m";

  std::string where = source.name();
  if (d.range.begin.valid())
    where += ":" + std::to_string(d.range.begin.line) + ":" + std::to_string(d.range.begin.col);
  where += ":";

  if (style.colour) {
    out += kBold + where + kReset + " " + colour + word + ":" + kReset + " " + kBold +
           d.message + kReset + "\n";
  } else {
    out += where + " " + word + ": " + d.message + "\n";
  }
  if (!d.range.begin.valid() || d.range.begin.line > source.lineCount()) return;
  Excerpt ex = excerpt(source.lineText(d.range.begin.line), d.range);
  out += ex.line + "\n";
  if (style.colour)
    out += kGreen + ex.marks + kReset + "\n";
  else
    out += ex.marks + "\n";
}

}  // namespace

std::string formatDiagnostic(const Diagnostic& d, const SourceBuffer& source,
                             const DiagnosticStyle& style) {
  std::string out;
  render(d, source, style, out);
  for (const Diagnostic& n : d.notes) render(n, source, style, out);
  return out;
}

}  // namespace btsynth::lang
