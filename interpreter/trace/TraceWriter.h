// SPDX-License-Identifier: GPL-3.0-or-later
// Writes the event trace of ../shared/spec/TRACE.md: one JSON object a line,
// flushed as it is written, so that a crash loses at most the line being
// written. The lines are also kept in memory for `check`, which re-reads
// the run from them and not from the synthesizer's data.
#pragma once

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace btsynth::interp {

class TraceWriter {
 public:
  using Json = nlohmann::ordered_json;

  TraceWriter() = default;
  ~TraceWriter();
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;

  // Opens (truncates) `path`; the error names the path and the reason.
  std::optional<std::string> open(const std::string& path);

  // Writes {"t": ticks/10, "ev": ev, ...fields}.
  void write(uint64_t ticks, const char* ev, Json fields = Json::object());

  const std::vector<std::string>& lines() const { return lines_; }
  // A write error seen since the last call, or the file found removed
  // (reported once, the run goes on).
  std::optional<std::string> takeError();

  static Json cell(int32_t row, int32_t col) { return Json::array({row, col}); }

 private:
  std::FILE* file_ = nullptr;
  std::string path_;
  std::vector<std::string> lines_;
  std::optional<std::string> error_;
  bool failed_ = false;
};

}  // namespace btsynth::interp
