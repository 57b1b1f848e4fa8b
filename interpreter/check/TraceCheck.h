// SPDX-License-Identifier: GPL-3.0-or-later
// The independent trace checker. From the recorded events alone (Trace.h)
// and the rules of the grid, it decides whether a run kept the grid rules and
// satisfied its missions; it shares no code with the synthesizer. The
// semantics it checks, and the exact report wording, are fixed in
// docs/trace-check.md.
//
//   checkMission     one mission's latest run: the `check NAME` statement
//   checkTrace       a whole trace: every mission run, and the grid rules
//   checkTraceFile   the same for a file (golden tests)
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "interpreter/check/Monitor.h"
#include "interpreter/check/Replay.h"
#include "interpreter/check/Trace.h"

namespace btsynth::check {

enum class MissionVerdict {
  Satisfied,        // the window closed with the mission's done line; nothing failed or open
  SatisfiedSoFar,   // nothing failed; the mission runs on, or something is still open
  Violated,         // a conjunct or a grid rule failed
  NotStarted,       // declared, but no start line
  NotDeclared,      // no mission line of that name
  Unreadable,       // its formula does not parse or is outside the fragment
  Failed,           // it stopped without success (a `failed` line); nothing it ran violated it
  Cancelled,        // it was cancelled while it ran (a `cancelled` line); nothing violated it
};

// "satisfied", "satisfied so far", "VIOLATED", ...
const char* missionVerdictText(MissionVerdict v);

struct CheckRequest {
  std::string mission;
  bool gridRules = true;    // also check the grid rules up to the window's end
};

struct CheckReport {
  std::string mission;
  MissionVerdict verdict = MissionVerdict::NotDeclared;
  std::string formula;          // as the mission line wrote it
  std::string problem;          // NotDeclared / Unreadable: why

  // The window (docs/trace-check.md, "Windows").
  double begin = 0, end = 0;
  double tick = kDefaultTick;
  bool done = false;
  int64_t cycles = 0;
  std::string endedBy;          // the mission that started and closed it, if any
  std::string lastRunEnd;       // the reason of the last `end` line in the window (a run stopped)
  bool stopped = false;         // closed by its `failed` or `cancelled` line
  std::string stopReason;
  std::string stopCode;         // its `code`, when the line has one
  bool stopAfterChange = false; // ... which a change of the session caused
  bool recurs = false;          // has a G F conjunct (the summary names cycles)
  std::optional<double> loopFrom;   // closed by a `loop` line: the run from then on repeats
  uint64_t observations = 0;

  std::vector<ConjunctReport> conjuncts;   // in formula order

  bool gridChecked = false;
  size_t gridEvents = 0;                    // world, cell, move, fact and collision lines checked
  std::vector<GridViolation> gridViolations;

  // Nothing it ran broke it: satisfied (so far), cancelled, or failed
  // because a change of the session left it no way to win (a failure with
  // no change behind it is a bug of btsynth, and does not pass).
  bool passed() const {
    return verdict == MissionVerdict::Satisfied || verdict == MissionVerdict::SatisfiedSoFar ||
           verdict == MissionVerdict::Cancelled || (verdict == MissionVerdict::Failed && stopAfterChange);
  }
  // The grid line (when checked), one line per conjunct, and the summary;
  // every line ends in '\n'.
  std::string text() const;
};

// The latest run of the mission (its last start line) against its formula
// (the last mission line of that name before that start).
CheckReport checkMission(const std::vector<TraceEvent>& events, const CheckRequest& request);
CheckReport checkMission(const std::vector<TraceEvent>& events, const std::string& missionName);

// The grid rules over the whole trace (Replay.h), end-of-trace rules included.
std::vector<GridViolation> checkGridRules(const std::vector<TraceEvent>& events);

struct TraceCheckResult {
  bool ok = false;
  std::vector<TraceError> errors;            // malformed lines: nothing else is checked
  std::vector<GridViolation> gridViolations;
  std::vector<CheckReport> runs;             // one per start line, in trace order
  std::string report;
};

// `name` heads the report (a file name, or "<trace>").
TraceCheckResult checkTrace(const TraceParseResult& trace, const std::string& name);
// True when the trace is well formed, keeps the grid rules, and no mission
// run is violated (an open conjunct is not a failure); `report` is filled
// either way.
bool checkTraceFile(const std::string& path, std::string& report);

}  // namespace btsynth::check
