// SPDX-License-Identifier: GPL-3.0-or-later
// The event trace (spec TRACE.md) read back as typed events. The checker
// trusts nothing it did not read here: every field it relies on is required
// and type-checked, every other known field is type-checked when present,
// unknown kinds and fields are kept or skipped as the contract allows. A bad
// line is a TraceError with its line number, never an exception or a crash.
#pragma once

#include <compare>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace btsynth::check {

// A grid cell `(row, col)`, 1-based as in the language.
struct GridCell {
  int64_t row = 0;
  int64_t col = 0;
  friend auto operator<=>(const GridCell&, const GridCell&) = default;
};

// "(r,c)", the way the trace and the language write a cell.
std::string cellText(GridCell c);

struct TraceRobot {
  std::string name;
  double radius = 0;
  double speed = 0;
};

// The grid rules a `world` line sets up; it replaces the previous one.
struct TraceWorld {
  int64_t rows = 0, cols = 0;
  double cellSide = 1.0;
  int moves = 4;                                   // 4 or 8
  std::vector<GridCell> blocked;                   // sorted, unique
  std::map<std::string, std::vector<GridCell>> regions;  // cells sorted, unique
  std::vector<GridCell> slippery;                  // sorted, unique
  double tick = 0.1;                               // seconds
  std::vector<std::string> inputs;                 // as listed
  std::vector<TraceRobot> robots;                  // as listed

  bool inside(GridCell c) const { return c.row >= 1 && c.row <= rows && c.col >= 1 && c.col <= cols; }
  bool isBlocked(GridCell c) const;
  bool isSlippery(GridCell c) const;
  const std::vector<GridCell>* region(const std::string& name) const;
  bool hasRobot(const std::string& name) const;
  bool hasInput(const std::string& name) const;
};

// ---- One struct per event kind ---------------------------------------------

struct WorldEvent     { std::shared_ptr<const TraceWorld> world; };
struct MissionEvent   { std::string name, formula, status, robot; int64_t btNodes = 0; };
struct WinningEvent   { std::string mission; int64_t cells = 0; bool realizable = true; std::string reason; };
struct StartEvent     { std::string mission; };
struct DoneEvent      { std::string mission; int64_t cycles = 0; };
// `failed` / `cancelled`: the mission stopped without success (a project addition).
struct StopEvent      { std::string mission, reason; bool cancelled = false; bool afterChange = false; };
// `end`: a run or step stopped (a project addition): done, amount, cap, interrupted.
struct EndEvent       { std::string reason; };
struct ActionEvent    { std::string robot, action, status; };
struct CellEvent      { std::string robot; GridCell cell; };
// `to` is where the robot will arrive; `intended` differs only on a slippery
// `from` (the environment chose). Absent `intended` reads as `to`.
struct MoveEvent      { std::string robot; GridCell from, to, intended; };
struct FactEvent      { std::string fact; bool value = false; };
struct EmitEvent      { std::string event; };
struct InputEvent     { std::string name; bool value = false; };
struct CollisionEvent { std::string robot, with; };
struct ErrorEvent     { std::string message; };
struct OtherEvent     { std::string ev; };   // a kind this checker does not know

using EventBody = std::variant<WorldEvent, MissionEvent, WinningEvent, StartEvent, DoneEvent,
                               StopEvent, EndEvent, ActionEvent, CellEvent, MoveEvent, FactEvent,
                               EmitEvent, InputEvent, CollisionEvent, ErrorEvent, OtherEvent>;

struct TraceEvent {
  size_t line = 0;      // 1-based line of the trace it came from (0: built in memory)
  double t = 0;         // simulated seconds, finite
  EventBody body;
};

// A line that is not a valid event.
struct TraceError {
  size_t line = 0;      // 1-based; 0 when the trace could not be read at all
  std::string message;
};

struct TraceParseResult {
  std::vector<TraceEvent> events;   // the good lines, in order
  std::vector<TraceError> errors;   // the bad ones, in order
  size_t lines = 0;                 // lines read, blank ones included
  bool ok() const { return errors.empty(); }
};

// Limits that keep hostile traces from hurting.
struct TraceLimits {
  size_t maxNesting = 64;             // JSON arrays/objects inside each other
  int64_t maxCoordinate = 1'000'000'000;  // |row|, |col|, rows, cols
};

// One JSON value (an already parsed line) as an event.
std::variant<TraceEvent, TraceError> parseTraceEvent(const nlohmann::json& value, size_t line,
                                                     const TraceLimits& limits = {});
// One line of text; blank lines are the caller's business.
std::variant<TraceEvent, TraceError> parseTraceLine(std::string_view text, size_t line,
                                                    const TraceLimits& limits = {});
// Lines numbered from 1; blank lines are skipped (but counted).
TraceParseResult parseTraceLines(const std::vector<std::string>& lines, const TraceLimits& limits = {});
TraceParseResult parseTraceText(std::string_view text, const TraceLimits& limits = {});
// A file that cannot be opened is one error with line 0.
TraceParseResult parseTraceFile(const std::string& path, const TraceLimits& limits = {});

}  // namespace btsynth::check
