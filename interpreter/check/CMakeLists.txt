# SPDX-License-Identifier: GPL-3.0-or-later
# The independent trace checker (README.md): reads a trace, checks the grid
# rules and each mission's semantics. Depends on the front end only.
add_library(btsynth_check STATIC
  AtomText.cpp
  Monitor.cpp
  Replay.cpp
  StateEval.cpp
  Trace.cpp
  TraceCheck.cpp
)
target_include_directories(btsynth_check PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(btsynth_check PUBLIC btsynth_lang nlohmann_json::nlohmann_json)
