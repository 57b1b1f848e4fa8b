// SPDX-License-Identifier: GPL-3.0-or-later
// The labels of a `mission` statement's report: its first line
// `mission NAME: FORMULA`, then one detail line a label, indented by two
// spaces ("  plan: ...", "  on TRIGGER: ...", "  queued after 1 mission").
// Missions.cpp prints them from here and the golden runner reads them from
// here (tests/golden/Transcript.h, `# report:`), so a case that does not
// pin a line is unchanged by any rewording of it, its label included.
#pragma once

#include <array>
#include <string_view>

namespace btsynth::interp::report {

inline constexpr std::string_view kTree = "behavior tree";
inline constexpr std::string_view kPlan = "plan";
inline constexpr std::string_view kCycle = "each cycle";
inline constexpr std::string_view kOn = "on";                   // "  on TRIGGER: ..."
// F goals planned in another order than written (SessionState::planMission).
inline constexpr std::string_view kGoalOrder = "goal order";
inline constexpr std::string_view kWinning = "winning set";
inline constexpr std::string_view kUnrealizable = "UNREALIZABLE";
// Too costly to decide (WinningResult::undecided): neither verdict holds.
inline constexpr std::string_view kUndecided = "UNDECIDED";
inline constexpr std::string_view kTook = "took";
inline constexpr std::string_view kQueued = "queued";           // "  queued: runs next", "  queued after N missions"
inline constexpr std::string_view kNotQueued = "not queued";

// Every label, in the order the lines come.
inline constexpr std::array kLabels = {kTree,      kPlan,     kCycle, kOn,     kGoalOrder, kWinning,
                                       kUnrealizable, kUndecided, kTook, kQueued, kNotQueued};

}  // namespace btsynth::interp::report
