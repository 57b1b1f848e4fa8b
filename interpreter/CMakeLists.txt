# SPDX-License-Identifier: GPL-3.0-or-later
# The interpreter core (interpreter/README.md): model, synthesis, winning
# sets, the BT engine, execution, the trace and the session that ties them.
add_library(btsynth_interpreter STATIC
  model/Model.cpp
  model/Resolver.cpp
  model/StateFormula.cpp
  bt/Tree.cpp
  bt/Engine.cpp
  bt/Sequence.cpp
  bt/ReactiveSequence.cpp
  bt/SequenceWithMemory.cpp
  bt/Fallback.cpp
  bt/ReactiveFallback.cpp
  bt/Condition.cpp
  bt/Action.cpp
  bt/OneTime.cpp
  bt/Reaction.cpp
  bt/TreePrinter.cpp
  bt/TreeExport.cpp
  bt/DotRender.cpp
  synthesis/Ground.cpp
  synthesis/BackChain.cpp
  synthesis/MissionSynthesis.cpp
  winning/Game.cpp
  winning/Fixpoints.cpp
  winning/WinningRegion.cpp
  exec/Executor.cpp
  trace/TraceWriter.cpp
  session/Session.cpp
  session/Declarations.cpp
  session/Missions.cpp
  session/Changes.cpp
  session/Save.cpp
  session/Commands.cpp
  session/Show.cpp
  session/Snapshot.cpp
)
target_include_directories(btsynth_interpreter PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(btsynth_interpreter
  PUBLIC btsynth_lang btsynth_world Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE btsynth_check btsynth_render btsynth_help Threads::Threads)

# `export bt NAME "F.svg"|"F.png"` draws with Graphviz's library when its
# headers are installed (Debian: libgraphviz-dev); without them those two say
# so. Only the headers are used: bt/DotRender.cpp dlopen()s libcgraph and libgvc
# on the first drawing, so they cost nothing at start-up (docs/performance.md).
# GLOBAL, so the tests can see whether the build has it.
pkg_check_modules(GVC QUIET IMPORTED_TARGET GLOBAL libgvc libcgraph)
if(GVC_FOUND)
  set_source_files_properties(bt/DotRender.cpp PROPERTIES COMPILE_DEFINITIONS BTSYNTH_HAVE_GRAPHVIZ
                                                           INCLUDE_DIRECTORIES "${GVC_INCLUDE_DIRS}")
  target_link_libraries(btsynth_interpreter PRIVATE ${CMAKE_DL_LIBS})
endif()

add_subdirectory(check)
# The command line and the prompt (interpreter/cli/README.md). Last, so that
# btsynth_interpreter exists when cli/ decides whether to build `btsynth`.
add_subdirectory(cli)
