// SPDX-License-Identifier: GPL-3.0-or-later
// The HTML replay of a run (docs/replay.md): one self-contained page, the
// template export/ReplayPage.html with the run's data inserted — every
// trace line, a title and, on request, a mission's winning set with its Γ
// layers. `export replay` builds it from the session's trace, `btsynth
// --replay TRACE.jsonl -o FILE.html` from a saved one.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace btsynth::interp {

// A mission's winning set as the page draws it; cells row-major, row 1 first.
struct ReplayWinning {
  std::string mission;
  int64_t rows = 0, cols = 0;
  std::optional<std::pair<int64_t, int64_t>> start;   // (row, col)
  bool realizable = false;
  std::vector<uint8_t> safe;                          // 1: in the safe set
  struct Leg {
    std::string action;                               // "MoveTo(T)"
    std::vector<int32_t> layer;                       // Γ layer, -1 outside the attractor
  };
  std::vector<Leg> legs;
};

struct ReplayInput {
  std::string title;                        // shown in the page's header
  const std::vector<std::string>* trace = nullptr;   // the trace's lines (JSON objects, as written)
  const ReplayWinning* winning = nullptr;   // optional
};

// The page's text. A trace line that is not a JSON object is an error
// naming its line (the caller checks the trace first; this is a bug guard).
struct ReplayPageResult {
  std::string html;
  std::string error;
  bool ok() const { return error.empty(); }
};
ReplayPageResult replayPage(const ReplayInput& in);

}  // namespace btsynth::interp
