// SPDX-License-Identifier: GPL-3.0-or-later
// One monitor per conjunct kind. A monitor is fed the observations of a
// mission's window in order (docs/trace-check.md, "Observations") and at the
// end says ok, open or FAIL with a one-line reason. Monitors read states only
// through StateEval, so they know nothing of how the trace was produced.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "interpreter/check/StateEval.h"
#include "interpreter/check/Trace.h"
#include "lang/Classifier.h"

namespace btsynth::check {

enum class ConjunctVerdict {
  Ok,     // holds over the window
  Open,   // not decided yet: a reach or an answer still to come
  Fail,   // violated
};

struct ConjunctReport {
  lang::ConjunctKind kind = lang::ConjunctKind::Safety;
  std::string formula;      // the conjunct as written, white space collapsed
  ConjunctVerdict verdict = ConjunctVerdict::Ok;
  std::string detail;       // e.g. "held over 312 observations"

  // "  ok   G !RZ1: held over 312 observations"
  std::string line() const;
};

// The state after one group of same-time events inside the window.
struct Observation {
  double t = 0;
  double tick = kDefaultTick;
  const EvalContext* ctx = nullptr;   // emitsNow = true
  // Decision points of the mission's robot: it is at rest when placed and
  // not in transit, or when its departure is in this very group.
  bool atRest = false;
  bool departed = false;    // it started a move in this group
  bool arrived = false;     // it completed a move in this group
  bool inLoop = false;      // inside the part of a lasso that repeats for ever
};

struct WindowEnd {
  bool done = false;        // the mission's done line closed the window
  int64_t cycles = 0;       // from that line
  double t = 0;             // the time of the window's last event
  double tick = kDefaultTick;
  // The window ends in a `loop` line: the run from this time on repeats
  // for ever, so every conjunct is decided (docs/trace-check.md, "Lassos").
  std::optional<double> loopFrom;
};

class Monitor {
 public:
  virtual ~Monitor() = default;
  // The next observation is at `next`; the state in between is `persisted`
  // (emitsNow = false). Called before every observation but the first.
  virtual void between(double next, const EvalContext& persisted) {}
  virtual void observe(const Observation& obs) = 0;
  virtual ConjunctReport finish(const WindowEnd& end) = 0;
};

// `text` is the conjunct as written; `triggerText` the trigger q as written
// (used by reaction reports).
std::unique_ptr<Monitor> makeMonitor(const lang::Conjunct& conjunct, std::string text,
                                     std::string triggerText);

}  // namespace btsynth::check
