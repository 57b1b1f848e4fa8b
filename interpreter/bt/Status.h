// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>

namespace btsynth::interp::bt {

enum class Status : uint8_t { Success, Failure, Running };

// A node's state after a tick, as the trace's `nodes` lines write it:
// what it returned, or Idle when the tick did not reach it.
enum class NodeState : uint8_t { Idle, Running, Success, Failure };

inline const char* nodeStateName(NodeState s) {
  switch (s) {
    case NodeState::Idle: return "idle";
    case NodeState::Running: return "running";
    case NodeState::Success: return "success";
    case NodeState::Failure: return "failure";
  }
  return "idle";
}

inline const char* statusName(Status s) {
  return s == Status::Success ? "success" : s == Status::Failure ? "failure" : "running";
}

}  // namespace btsynth::interp::bt
