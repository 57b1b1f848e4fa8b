// SPDX-License-Identifier: GPL-3.0-or-later
// Writes the event trace (docs/trace-format.md): one JSON object a line,
// flushed as it is written, so that a crash loses at most the line being
// written. The lines are also kept in memory for `check`, which re-reads
// the run from them and not from the synthesizer's data.
//
// One function per event kind, taking the struct the reader fills
// (check/Trace.h): what is written is what is read, field for field, and
// tests/interpreter/trace/TraceRoundTripTest.cpp reads every kind back.
#pragma once

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "interpreter/check/Trace.h"
#include "interpreter/model/SimTime.h"
#include "world/Grid.h"

namespace btsynth::interp {

class TraceWriter {
 public:
  TraceWriter() = default;
  ~TraceWriter();
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;

  // Opens (truncates) `path`; the error names the path and the reason.
  std::optional<std::string> open(const std::string& path);

  // ---- The event kinds, in the order of docs/trace-format.md ---------------
  void world(SimTime t, const check::TraceWorld& w);
  void mission(SimTime t, const check::MissionEvent& e);
  void winning(SimTime t, const check::WinningEvent& e);
  void replan(SimTime t, const check::ReplanEvent& e);
  void start(SimTime t, const check::StartEvent& e);
  void done(SimTime t, const check::DoneEvent& e);
  void stop(SimTime t, const check::StopEvent& e);         // `failed` or `cancelled`
  void end(SimTime t, const check::EndEvent& e);
  void loop(SimTime t, const check::LoopEvent& e);       // from: a time of this trace
  void action(SimTime t, const check::ActionEvent& e);
  void cell(SimTime t, const check::CellEvent& e);
  void move(SimTime t, const check::MoveEvent& e);
  void fact(SimTime t, const check::FactEvent& e);
  void emit(SimTime t, const check::EmitEvent& e);
  void input(SimTime t, const check::InputEvent& e);
  void collision(SimTime t, const check::CollisionEvent& e);
  void error(SimTime t, const check::ErrorEvent& e);
  void tree(SimTime t, const check::TreeEvent& e);       // --trace-nodes only
  void nodes(SimTime t, const check::NodesEvent& e);     // --trace-nodes only
  // Any kind but OtherEvent, by what it holds.
  void write(SimTime t, const check::EventBody& body);

  const std::vector<std::string>& lines() const { return lines_; }
  // A write error seen since the last call, or the file found removed
  // (reported once, the run goes on).
  std::optional<std::string> takeError();

  // A world line's fields without "t" and "ev": also `export world`'s format.
  static nlohmann::ordered_json worldFields(const check::TraceWorld& w);
  // The trace's form of a grid cell.
  static check::GridCell gridCell(world::Cell c) { return {c.row, c.col}; }

 private:
  struct Line;   // the JSON object being built (TraceWriter.cpp)
  void emitLine(const Line& line);

  std::FILE* file_ = nullptr;
  std::string path_;
  std::vector<std::string> lines_;
  std::optional<std::string> error_;
  bool failed_ = false;
};

}  // namespace btsynth::interp
