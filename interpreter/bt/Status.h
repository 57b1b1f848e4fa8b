// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>

namespace btsynth::interp::bt {

enum class Status : uint8_t { Success, Failure, Running };

inline const char* statusName(Status s) {
  return s == Status::Success ? "success" : s == Status::Failure ? "failure" : "running";
}

}  // namespace btsynth::interp::bt
