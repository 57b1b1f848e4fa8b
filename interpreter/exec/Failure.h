// SPDX-License-Identifier: GPL-3.0-or-later
// Why an action or a mission failed: a stable code (the trace's `code`,
// docs/trace-format.md) and the words a person reads after it. One list for
// the console lines, the trace, `show missions` and `check`.
#pragma once

#include <cstdint>
#include <string>

namespace btsynth::interp {

enum class FailureCode : uint8_t {
  // An action's failure.
  HaltedByReaction,     // a reaction's answer comes first (its trigger is pending)
  ConditionChanged,     // a condition above it in the tree now holds or fails (a precondition, a goal)
  Preempted,            // another action runs instead (one action at a time)
  Replanned,            // a change re-planned the mission; its new tree starts over
  MissionStopped,       // its mission failed or was cancelled
  LeftWinningSet,       // the robot is outside the move's winning set (a bug)
  Collision,            // the footprint touched an obstacle (a bug)
  // A mission's failure.
  UnrealizableAfterChange,
  UnrealizableAtStart,  // from the state it starts in (not the one predicted)
  Cancelled,            // `cancel NAME` while it ran
  CancelledWhileQueued,
  TreeFailed,           // its tree returned failure (a bug)
};

// The trace's spelling: `halted_by_reaction`, `condition_changed`, ...
const char* failureCodeName(FailureCode code);

struct Failure {
  FailureCode code = FailureCode::TreeFailed;
  std::string reason;   // words, e.g. "the reaction G (alarm -> F B) comes first"
};

}  // namespace btsynth::interp
