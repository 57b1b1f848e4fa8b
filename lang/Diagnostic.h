// SPDX-License-Identifier: GPL-3.0-or-later
// User errors are values: a Diagnostic says what is wrong and where, and the
// printer renders it the LLVM way (the source line as written, the caret
// under the column, '~' across the rest of the range):
//   FILE:LINE:COL: error: MESSAGE
//   the source line
//       ^~~~
// Notes ride along (e.g. "to match this '('").
#pragma once

#include <string>
#include <vector>

#include "lang/Source.h"

namespace btsynth::lang {

enum class Severity { Error, Warning, Note };

struct Diagnostic {
  Severity severity = Severity::Error;
  SourceRange range;       // invalid (line 0) for diagnostics with no position
  std::string message;
  std::vector<Diagnostic> notes;

  static Diagnostic error(SourceRange range, std::string message);
  static Diagnostic note(SourceRange range, std::string message);
  Diagnostic& withNote(SourceRange range, std::string message);
};

using Diagnostics = std::vector<Diagnostic>;

struct DiagnosticStyle {
  bool colour = false;     // ANSI colours: only on a terminal, never with NO_COLOR
};

// Renders `d` (and its notes) against `source`; the file name comes from the
// buffer. A diagnostic with no position prints as "FILE: error: MESSAGE".
std::string formatDiagnostic(const Diagnostic& d, const SourceBuffer& source,
                             const DiagnosticStyle& style = {});

}  // namespace btsynth::lang
