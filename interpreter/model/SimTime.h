// SPDX-License-Identifier: GPL-3.0-or-later
// Simulated time: a whole number of ticks. The one place that knows how
// long a tick is (0.1 s, docs/semantics.md "Execution choices"), how
// seconds round to ticks, and how a time is printed ("12.3 s"). Everything
// else counts ticks and prints at the edges through this type.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>

namespace btsynth::interp {

class SimTime {
 public:
  static constexpr uint64_t kTicksPerSecond = 10;
  static constexpr double kTickSeconds = 1.0 / double(kTicksPerSecond);

  constexpr SimTime() = default;
  static constexpr SimTime ofTicks(uint64_t ticks) { return SimTime(ticks); }
  // `seconds` rounded to the nearest tick; nullopt when negative, not
  // finite, or beyond `maxSeconds`.
  static std::optional<SimTime> ofSeconds(double seconds, double maxSeconds = 1e9) {
    if (!(seconds >= 0) || !std::isfinite(seconds) || seconds > maxSeconds) return std::nullopt;
    return SimTime(uint64_t(std::llround(seconds * double(kTicksPerSecond))));
  }

  constexpr uint64_t ticks() const { return ticks_; }
  constexpr double seconds() const { return double(ticks_) / double(kTicksPerSecond); }
  // "12.3": as many decimals as the tick needs.
  std::string number() const {
    return std::to_string(ticks_ / kTicksPerSecond) + "." + std::to_string(ticks_ % kTicksPerSecond);
  }
  std::string text() const { return number() + " s"; }   // "12.3 s"

  friend constexpr auto operator<=>(SimTime, SimTime) = default;

 private:
  constexpr explicit SimTime(uint64_t ticks) : ticks_(ticks) {}
  uint64_t ticks_ = 0;
};

}  // namespace btsynth::interp
