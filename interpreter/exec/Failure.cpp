// SPDX-License-Identifier: GPL-3.0-or-later
#include "interpreter/exec/Failure.h"

namespace btsynth::interp {

const char* failureCodeName(FailureCode code) {
  switch (code) {
    case FailureCode::HaltedByReaction: return "halted_by_reaction";
    case FailureCode::ConditionChanged: return "condition_changed";
    case FailureCode::Preempted: return "preempted";
    case FailureCode::Replanned: return "replanned";
    case FailureCode::MissionStopped: return "mission_stopped";
    case FailureCode::LeftWinningSet: return "left_winning_set";
    case FailureCode::Collision: return "collision";
    case FailureCode::UnrealizableAfterChange: return "unrealizable_after_change";
    case FailureCode::UnrealizableAtStart: return "unrealizable_at_start";
    case FailureCode::Cancelled: return "cancelled";
    case FailureCode::CancelledWhileQueued: return "cancelled_while_queued";
    case FailureCode::TreeFailed: return "tree_failed";
  }
  return "tree_failed";
}

}  // namespace btsynth::interp
