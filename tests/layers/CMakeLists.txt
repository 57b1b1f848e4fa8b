# SPDX-License-Identifier: GPL-3.0-or-later
# The layering of the sources, as the build declares it: a file may include
# headers of its own folder and of the folders whose libraries its target
# links (directly or through them). The allowed folders are computed here
# from the targets' link libraries, so CMake is the one source of truth;
# CheckLayers.cmake scans the includes when the test runs.

# The folder a btsynth_* library is built from, or "" for other targets.
function(_btsynth_folder_of target out)
  set(folders lang lang world world render render check interpreter/check cli interpreter/cli)
  foreach(f model bt export synthesis winning trace exec session)
    list(APPEND folders ${f} interpreter/${f})
  endforeach()
  string(REGEX REPLACE "^btsynth_" "" short "${target}")
  list(FIND folders "${short}" i)
  if(i EQUAL -1 OR NOT target MATCHES "^btsynth_")
    set(${out} "" PARENT_SCOPE)
  else()
    math(EXPR j "${i} + 1")
    list(GET folders ${j} folder)
    set(${out} "${folder}" PARENT_SCOPE)
  endif()
endfunction()

# Every folder `target` may include from: its links, and what they export.
function(_btsynth_allowed target out)
  set(seen "")
  get_target_property(todo ${target} LINK_LIBRARIES)
  if(NOT todo)
    set(todo "")
  endif()
  while(todo)
    list(POP_FRONT todo dep)
    string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" dep "${dep}")
    if(NOT TARGET ${dep} OR dep IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${dep})
    get_target_property(more ${dep} INTERFACE_LINK_LIBRARIES)
    if(more)
      list(APPEND todo ${more})
    endif()
  endwhile()
  set(folders "")
  foreach(dep ${seen})
    _btsynth_folder_of(${dep} f)
    if(f)
      list(APPEND folders ${f})
    endif()
  endforeach()
  set(${out} "${folders}" PARENT_SCOPE)
endfunction()

set(rules "")
foreach(target btsynth_lang btsynth_world btsynth_render btsynth_check btsynth_cli ${BTSYNTH_INTERPRETER_LIBS})
  _btsynth_folder_of(${target} folder)
  _btsynth_allowed(${target} allowed)
  string(REPLACE ";" "," allowed "${allowed}")
  list(APPEND rules "${folder}=${allowed}")
endforeach()
# main() belongs to the executable, which links the whole core.
if(TARGET btsynth)
  _btsynth_allowed(btsynth allowed)
  string(REPLACE ";" "," allowed "${allowed}")
  list(APPEND rules "interpreter/cli/main.cpp=${allowed}")
endif()
string(REPLACE ";" "|" rules "${rules}")

add_test(NAME layers.includes_follow_the_declared_dependencies
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} "-DRULES=${rules}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckLayers.cmake)
