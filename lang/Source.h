// SPDX-License-Identifier: GPL-3.0-or-later
// A source buffer: one file's (or one prompt entry's) text with its name and
// line table, so that diagnostics can quote the line they point at.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace btsynth::lang {

// 1-based line and column; columns count bytes (UTF-8 code units).
struct SourceLoc {
  uint32_t line = 0;
  uint32_t col = 0;
  bool valid() const { return line != 0; }
  friend bool operator==(const SourceLoc&, const SourceLoc&) = default;
};

// Half-open in spirit: `end` is the last character covered (inclusive), on
// the same line as `begin` when the range is used for a `~` underline.
struct SourceRange {
  SourceLoc begin;
  SourceLoc end;
  friend bool operator==(const SourceRange&, const SourceRange&) = default;
};

class SourceBuffer {
 public:
  SourceBuffer(std::string name, std::string text);

  const std::string& name() const { return name_; }
  const std::string& text() const { return text_; }
  // The text of line `line` (1-based), without its newline; empty past the end.
  std::string_view lineText(uint32_t line) const;
  uint32_t lineCount() const { return static_cast<uint32_t>(line_starts_.size()); }
  SourceLoc locationOf(size_t offset) const;

 private:
  std::string name_;
  std::string text_;
  std::vector<size_t> line_starts_;
};


}  // namespace btsynth::lang
