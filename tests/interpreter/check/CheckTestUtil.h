// SPDX-License-Identifier: GPL-3.0-or-later
// Hand-written traces for the checker tests: a small world and helpers that
// parse a trace text and insist it is well formed.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "interpreter/check/TraceCheck.h"

namespace btsynth::check::test {

// 3 by 4, 4-moves:       col 1   2    3    4
//                row 1    .     .   RZ    .
//                row 2    .     #    .    .
//                row 3    ~     .    .   goal
// (# blocked, ~ slippery); robot R; input alarm.
inline const std::string kWorld =
    R"J({"t":0,"ev":"world","rows":3,"cols":4,"cell":1.0,"moves":4,"blocked":[[2,2]],)J"
    R"J("regions":{"RZ":[[1,3]],"goal":[[3,4]],"top":[[1,1],[1,2],[1,3],[1,4]]},"slippery":[[3,1]],)J"
    R"J("tick":0.1,"inputs":["alarm"],"robots":[{"name":"R","radius":0.3,"speed":1.0}]})J"
    "\n";

inline std::vector<TraceEvent> eventsOf(const std::string& text) {
  TraceParseResult r = parseTraceText(text);
  for (const TraceError& e : r.errors) ADD_FAILURE() << "line " << e.line << ": " << e.message;
  return r.events;
}

// The grid violations of a trace, as "line N: message".
inline std::vector<std::string> gridViolationsOf(const std::string& text) {
  std::vector<std::string> out;
  for (const GridViolation& v : checkGridRules(eventsOf(text)))
    out.push_back("line " + std::to_string(v.line) + ": " + v.message);
  return out;
}

inline std::string reportOf(const std::string& text, const std::string& mission) {
  return checkMission(eventsOf(text), mission).text();
}

}  // namespace btsynth::check::test
