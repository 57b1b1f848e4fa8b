// SPDX-License-Identifier: GPL-3.0-or-later
// The event trace (docs/trace-format.md, extending the spec's TRACE.md) read back as typed events. The checker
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

// The tick of a trace whose world line gives none (spec TRACE.md): the
// checker's one copy, independent of the interpreter's SimTime.
inline constexpr double kDefaultTick = 0.1;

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
  friend bool operator==(const TraceRobot&, const TraceRobot&) = default;
};

// The grid rules a `world` line sets up; it replaces the previous one.
// An agent the environment moves (issue 12): where it starts, its
// footprint and the rule of its moves (docs/semantics.md, "Environment
// agents").
struct TraceAgent {
  std::string name;
  GridCell cell;                  // its start
  double radius = 0;
  int moves = 8;                  // 4 or 8 neighbours, and staying
  int64_t every = 1;              // it moves on one step in `every`
  std::string chases;             // the robot it chases, or empty (free)
  std::string region;             // the region it keeps to, or empty
  friend bool operator==(const TraceAgent&, const TraceAgent&) = default;
};

struct TraceWorld {
  int64_t rows = 0, cols = 0;
  double cellSide = 1.0;
  int moves = 4;                                   // 4 or 8
  std::vector<GridCell> blocked;                   // sorted, unique
  std::map<std::string, std::vector<GridCell>> regions;  // cells sorted, unique
  std::vector<GridCell> slippery;                  // sorted, unique
  double tick = kDefaultTick;                      // seconds
  std::vector<std::string> inputs;                 // as listed
  std::vector<TraceRobot> robots;                  // as listed
  std::vector<TraceAgent> agents;                  // as listed

  bool inside(GridCell c) const { return c.row >= 1 && c.row <= rows && c.col >= 1 && c.col <= cols; }
  bool isBlocked(GridCell c) const;
  bool isSlippery(GridCell c) const;
  const std::vector<GridCell>* region(const std::string& name) const;
  bool hasRobot(const std::string& name) const;
  bool hasInput(const std::string& name) const;
  const TraceAgent* agent(const std::string& name) const;
  friend bool operator==(const TraceWorld&, const TraceWorld&) = default;
};

// ---- One struct per event kind ---------------------------------------------
// The contract of each kind is docs/trace-format.md. The writer
// (interpreter/trace/TraceWriter.h) takes these same structs, one function a
// kind, and TraceRoundTripTest reads back what it writes.

struct WorldEvent {
  std::shared_ptr<const TraceWorld> world;
  friend bool operator==(const WorldEvent& a, const WorldEvent& b) {
    return a.world && b.world ? *a.world == *b.world : a.world == b.world;
  }
};
struct MissionEvent   { std::string name, formula, status, robot; int64_t btNodes = 0;
                        friend bool operator==(const MissionEvent&, const MissionEvent&) = default; };
struct WinningEvent   { std::string mission; int64_t cells = 0; bool realizable = true; std::string reason;
                        friend bool operator==(const WinningEvent&, const WinningEvent&) = default; };
// `replan`: a change re-solved a mission (a project addition).
struct ReplanEvent    { std::string mission, cause; bool realizable = true; int64_t cells = 0; std::string reason;
                        bool queued = false;
                        friend bool operator==(const ReplanEvent&, const ReplanEvent&) = default; };
struct StartEvent     { std::string mission;
                        friend bool operator==(const StartEvent&, const StartEvent&) = default; };
struct DoneEvent      { std::string mission; int64_t cycles = 0;
                        friend bool operator==(const DoneEvent&, const DoneEvent&) = default; };
// `failed` / `cancelled`: the mission stopped without success (a project addition).
struct StopEvent      { std::string mission, reason; bool cancelled = false; bool afterChange = false; std::string code;
                        friend bool operator==(const StopEvent&, const StopEvent&) = default; };
// `end`: a run or step stopped (a project addition): done, amount, cap,
// interrupted, after `ticks` ticks.
struct EndEvent       { std::string reason; int64_t ticks = 0;
                        friend bool operator==(const EndEvent&, const EndEvent&) = default; };
// The run from `from` up to this line repeats for ever: the state here is
// the state at `from` again (a counter-strategy's losing run, a lasso).
struct LoopEvent      { double from = 0;
                        friend bool operator==(const LoopEvent&, const LoopEvent&) = default; };
// `halted`: a failure because a higher-priority branch took over; on a
// failure, `code` and `reason` say why (a project addition).
struct ActionEvent    { std::string robot, action, status; bool halted = false; std::string code, reason;
                        friend bool operator==(const ActionEvent&, const ActionEvent&) = default; };
// A robot's cell, or with `agent` an environment agent's (then `robot` is empty).
struct CellEvent      { std::string robot; GridCell cell; std::string agent = {};
                        friend bool operator==(const CellEvent&, const CellEvent&) = default; };
// `to` is where the robot will arrive; `intended` differs only on a slippery
// `from` (the environment chose). Absent `intended` reads as `to`.
struct MoveEvent      { std::string robot; GridCell from, to, intended;
                        friend bool operator==(const MoveEvent&, const MoveEvent&) = default; };
struct FactEvent      { std::string fact; bool value = false;
                        friend bool operator==(const FactEvent&, const FactEvent&) = default; };
struct EmitEvent      { std::string event;
                        friend bool operator==(const EmitEvent&, const EmitEvent&) = default; };
struct InputEvent     { std::string name; bool value = false;
                        friend bool operator==(const InputEvent&, const InputEvent&) = default; };
struct CollisionEvent { std::string robot, with;
                        friend bool operator==(const CollisionEvent&, const CollisionEvent&) = default; };
struct ErrorEvent     { std::string message;
                        friend bool operator==(const ErrorEvent&, const ErrorEvent&) = default; };
// `tree` (--trace-nodes, a project addition): a mission's tree as the
// executor took it up, its nodes numbered in preorder; `parent` is -1 at
// the root.
struct TreeNode       { int64_t id = 0; std::string kind, label; int64_t parent = -1;
                        friend bool operator==(const TreeNode&, const TreeNode&) = default; };
struct TreeEvent      { std::string mission; std::vector<TreeNode> nodes;
                        friend bool operator==(const TreeEvent&, const TreeEvent&) = default; };
// `nodes` (--trace-nodes): the nodes of the mission's latest tree whose
// state (idle, running, success, failure) changed at this tick.
struct NodesEvent     { std::string mission; std::vector<std::pair<int64_t, std::string>> set;
                        friend bool operator==(const NodesEvent&, const NodesEvent&) = default; };
struct OtherEvent     { std::string ev;    // a kind this checker does not know
                        friend bool operator==(const OtherEvent&, const OtherEvent&) = default; };

using EventBody = std::variant<WorldEvent, MissionEvent, WinningEvent, ReplanEvent, StartEvent, DoneEvent,
                               StopEvent, EndEvent, LoopEvent, ActionEvent, CellEvent, MoveEvent, FactEvent,
                               EmitEvent, InputEvent, CollisionEvent, ErrorEvent, TreeEvent, NodesEvent, OtherEvent>;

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
