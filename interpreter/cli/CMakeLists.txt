# SPDX-License-Identifier: GPL-3.0-or-later
# The command line and the prompt (README.md).

# Everything but main(): it needs only StatementRunner.h, lang/Source.h and
# readline, never the interpreter core, so tests drive it with a fake runner.
add_library(btsynth_cli STATIC
  Colour.cpp
  CommandLine.cpp
  Driver.cpp
  HistoryFile.cpp
  Interrupt.cpp
  ReadlineLineReader.cpp
  Repl.cpp
  ScriptFile.cpp
  ScriptedLineReader.cpp)
target_include_directories(btsynth_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(btsynth_cli PRIVATE BTSYNTH_VERSION="${PROJECT_VERSION}")
target_link_libraries(btsynth_cli PUBLIC btsynth_lang PRIVATE PkgConfig::READLINE)

if(TARGET btsynth_interpreter)
  add_executable(btsynth main.cpp)
  target_link_libraries(btsynth PRIVATE btsynth_cli btsynth_interpreter)
endif()
