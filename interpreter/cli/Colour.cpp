// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/cli/Colour.h"

#include <cstdlib>
#include <cstring>

#include <unistd.h>

namespace btsynth::cli {

bool useColour(bool isTerminal, const char* noColor, const char* term) {
  if (!isTerminal) return false;
  if (noColor != nullptr && noColor[0] != '\0') return false;
  if (term != nullptr && std::strcmp(term, "dumb") == 0) return false;
  return true;
}

bool useColour(int fd) {
  return useColour(::isatty(fd) == 1, std::getenv("NO_COLOR"), std::getenv("TERM"));
}

}  // namespace btsynth::cli
