// SPDX-License-Identifier: GPL-3.0-or-later
// Replays a trace one event at a time: the current grid rules, where each
// robot is and whether it is moving, the facts, the inputs and the events of
// the current instant. Every grid rule of docs/trace-check.md is checked as
// the event is applied; a violation is recorded and the replay follows what
// the trace says, so that one bad line yields one message, not a cascade.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "interpreter/check/Trace.h"

namespace btsynth::check {

// Two trace times closer than this are the same instant.
inline constexpr double kTimeEpsilon = 1e-6;

struct GridViolation {
  size_t line = 0;
  double t = 0;
  std::string message;
};

struct RobotState {
  std::optional<GridCell> cell;     // where it is; in transit, where it departed
  std::optional<MoveEvent> move;    // the move in progress
  double departedAt = 0;
  // A cell event with no move may (re)place the robot: its first one, and
  // its first after each world line (the world was rebuilt).
  bool mayPlace = true;
  uint64_t departures = 0;          // moves started
  uint64_t arrivals = 0;            // moves completed
};

// An environment agent as the trace has it (issue 12).
struct AgentTrack {
  std::optional<GridCell> cell;
  uint64_t steps = 0;               // cells entered after the first
  std::optional<double> lastAt;     // the time of its last cell line
};

class Replay {
 public:
  void apply(const TraceEvent& event);
  // End-of-trace rules (cells that never met a world line).
  void finish();

  const TraceWorld* world() const { return world_.get(); }
  double tick() const { return world_ ? world_->tick : kDefaultTick; }
  double now() const { return now_; }
  size_t applied() const { return applied_; }

  const RobotState* robot(const std::string& name) const;
  const AgentTrack* agent(const std::string& name) const;
  const std::map<std::string, AgentTrack>& agents() const { return agents_; }
  bool isRobot(const std::string& name) const;
  // The first robot the current world lists, else the first robot seen.
  std::string firstRobot() const;

  // Facts and events are kept in canonical spelling (AtomText.h).
  bool fact(const std::string& canonical) const { return facts_.count(canonical) != 0; }
  const std::set<std::string>& facts() const { return facts_; }
  bool emittedNow(const std::string& canonical) const { return emits_.count(canonical) != 0; }
  bool isInput(const std::string& name) const;
  bool input(const std::string& name) const;
  // The inputs that are true now.
  std::set<std::string> trueInputs() const;

  const std::vector<GridViolation>& violations() const { return violations_; }

 private:
  void checkTime(const TraceEvent& e);
  void applyWorld(const TraceEvent& e, const WorldEvent& w);
  void applyCell(const TraceEvent& e, const CellEvent& c);
  void applyMove(const TraceEvent& e, const MoveEvent& m);
  // An agent's cell: a neighbour of its last (in its region, not blocked),
  // and, with the robot's step at the same instant, never touching it.
  void applyAgentCell(const TraceEvent& e, const CellEvent& c);
  // The robot's step that ended at `step_` is judged against the agents
  // that did not move in it, once the trace has moved past its instant.
  void settleStep(const TraceEvent& e);
  // The footprints of `robot` moving rFrom -> rTo and agent `a` moving
  // aFrom -> aTo in the same step (at constant speeds) touch.
  bool touchesAgent(const std::string& robot, GridCell rFrom, GridCell rTo, const TraceAgent& a, GridCell aFrom,
                    GridCell aTo) const;
  void meetingViolation(const TraceEvent& e, const std::string& robot, GridCell rFrom, GridCell rTo,
                        const TraceAgent& a, GridCell aFrom, GridCell aTo);
  void applyFact(const TraceEvent& e, const FactEvent& f);
  // A robot's position or an object's location cell must lie on the grid
  // (and, for a robot, not be blocked); before any world line the check
  // waits for the first one.
  void checkPlace(const TraceEvent& e, GridCell c, const std::string& what, bool robot);
  // `to` is a free neighbour of `from` inside the grid; `what` names it.
  bool checkStep(const TraceEvent& e, const std::string& robot, GridCell from, GridCell to,
                 const char* what);
  void violation(const TraceEvent& e, std::string message);

  struct Deferred {
    size_t line;
    double t;
    GridCell cell;
    std::string what;
    bool robot;
  };

  std::shared_ptr<const TraceWorld> world_;
  std::map<std::string, RobotState> robots_;
  std::vector<std::string> robot_order_;      // first seen first
  std::set<std::string> facts_;
  std::set<std::string> emits_;
  std::map<std::string, bool> inputs_;
  std::map<std::string, AgentTrack> agents_;
  // The robot's last arrival, while agents may still answer at its instant.
  struct Step {
    std::string robot;
    GridCell from, to;
    double t = 0;
    size_t line = 0;                 // of its arrival
    std::set<std::string> moved;     // agents whose cell line came at t
  };
  std::optional<Step> step_;
  std::vector<Deferred> deferred_;
  std::vector<GridViolation> violations_;
  double now_ = 0;
  bool started_ = false;
  size_t applied_ = 0;
};

// "7 by 9", for messages.
std::string gridText(const TraceWorld& w);
// A time with as many decimals as the tick needs (at least one): "12.3".
std::string timeText(double t, double tick);

}  // namespace btsynth::check
