# SPDX-License-Identifier: GPL-3.0-or-later
# The interpreter core (interpreter/README.md): one library per folder, each
# linking only the folders below it. tests/layers/CheckLayers.cmake (CTest
# `layers.includes_follow_the_declared_dependencies`) fails when a file
# includes a header of a folder its library does not declare.
#
#   model      lang world
#   bt         (nothing)
#   export     bt render
#   synthesis  model bt
#   winning    model synthesis
#   trace      model check
#   exec       model bt synthesis winning trace
#   session    all of the above, lang's help
#   check, cli their own CMakeLists.txt
add_library(btsynth_model STATIC
  model/Model.cpp
  model/Resolver.cpp
  model/StateFormula.cpp)
target_link_libraries(btsynth_model PUBLIC btsynth_lang btsynth_world)

add_library(btsynth_bt STATIC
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
  bt/TreePrinter.cpp)
target_include_directories(btsynth_bt PUBLIC ${PROJECT_SOURCE_DIR})

# The replay page's template (export/ReplayPage.html) compiled in as text.
set(REPLAY_PAGE_CPP ${CMAKE_CURRENT_BINARY_DIR}/ReplayPageText.cpp)
add_custom_command(OUTPUT ${REPLAY_PAGE_CPP}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/export/ReplayPage.html
          -DOUTPUT=${REPLAY_PAGE_CPP} -DSYMBOL=kReplayPageTemplate -P ${CMAKE_CURRENT_SOURCE_DIR}/export/EmbedText.cmake
  DEPENDS export/ReplayPage.html ${CMAKE_CURRENT_SOURCE_DIR}/export/EmbedText.cmake
  COMMENT "Embedding the replay page")
add_library(btsynth_export STATIC
  export/TreeExport.cpp
  export/DotRender.cpp
  export/ReplayPage.cpp
  ${REPLAY_PAGE_CPP})
target_link_libraries(btsynth_export PUBLIC btsynth_bt PRIVATE btsynth_render nlohmann_json::nlohmann_json)

add_library(btsynth_synthesis STATIC
  synthesis/Ground.cpp
  synthesis/BackChain.cpp
  synthesis/MissionSynthesis.cpp)
target_link_libraries(btsynth_synthesis PUBLIC btsynth_model btsynth_bt)

add_library(btsynth_winning STATIC
  winning/Game.cpp
  winning/Fixpoints.cpp
  winning/Cut.cpp
  winning/WinningRegion.cpp
  winning/ProductGame.cpp
  winning/AgentGame.cpp
  winning/VisitGame.cpp)
target_link_libraries(btsynth_winning PUBLIC btsynth_model btsynth_synthesis PRIVATE Threads::Threads)

add_library(btsynth_trace STATIC trace/TraceWriter.cpp)
target_link_libraries(btsynth_trace PUBLIC btsynth_model btsynth_check nlohmann_json::nlohmann_json)

add_library(btsynth_exec STATIC exec/Executor.cpp exec/Failure.cpp exec/NodeTrace.cpp)
target_link_libraries(btsynth_exec PUBLIC btsynth_model btsynth_bt btsynth_synthesis btsynth_winning btsynth_trace
                                          Eigen3::Eigen)

add_library(btsynth_session STATIC
  session/Session.cpp
  session/Declarations.cpp
  session/Missions.cpp
  session/Changes.cpp
  session/Save.cpp
  session/Files.cpp
  session/Commands.cpp
  session/Show.cpp
  session/Counter.cpp
  session/Snapshot.cpp)
target_link_libraries(btsynth_session
  PUBLIC btsynth_exec
  PRIVATE btsynth_export btsynth_check btsynth_render)

# What the tests, the bench and `btsynth` link: the whole core.
add_library(btsynth_interpreter INTERFACE)
target_link_libraries(btsynth_interpreter INTERFACE btsynth_session)
set(BTSYNTH_INTERPRETER_LIBS btsynth_model btsynth_bt btsynth_export btsynth_synthesis btsynth_winning
                             btsynth_trace btsynth_exec btsynth_session PARENT_SCOPE)

# `export bt NAME "F.svg"|"F.png"` draws with Graphviz's library when its
# headers are installed (Debian: libgraphviz-dev); without them those two say
# so. Only the headers are used: export/DotRender.cpp dlopen()s libcgraph and
# libgvc on the first drawing, so they cost nothing at start-up
# (docs/performance.md). GLOBAL, so the tests can see whether the build has it.
pkg_check_modules(GVC QUIET IMPORTED_TARGET GLOBAL libgvc libcgraph)
if(GVC_FOUND)
  set_source_files_properties(export/DotRender.cpp PROPERTIES COMPILE_DEFINITIONS BTSYNTH_HAVE_GRAPHVIZ
                                                               INCLUDE_DIRECTORIES "${GVC_INCLUDE_DIRS}")
  target_link_libraries(btsynth_export PRIVATE ${CMAKE_DL_LIBS})
endif()

add_subdirectory(check)
# The command line and the prompt (interpreter/cli/README.md). Last, so that
# btsynth_interpreter exists when cli/ decides whether to build `btsynth`.
add_subdirectory(cli)
