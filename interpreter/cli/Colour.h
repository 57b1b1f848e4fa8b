// SPDX-License-Identifier: GPL-3.0-or-later
// Whether to colour what goes to a file descriptor: only a terminal, never
// when NO_COLOR is set to a non-empty value (https://no-color.org) and never
// on TERM=dumb.
#pragma once

namespace btsynth::cli {

bool useColour(int fd);

// The decision itself, with the environment passed in (for tests); a null
// pointer is an unset variable.
bool useColour(bool isTerminal, const char* noColor, const char* term);

}  // namespace btsynth::cli
