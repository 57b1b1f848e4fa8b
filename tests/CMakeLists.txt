# SPDX-License-Identifier: GPL-3.0-or-later
# One folder per area; each registers its own GoogleTest executables with CTest.
include(GoogleTest)
foreach(area support lang world render interpreter cli golden fuzz robustness layers replay)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

# The paper's examples in samples/ stay copies of the spec's, which must run as written.
foreach(example paper_scenario1 paper_scenario2 unrealizable)
  set(spec ${PROJECT_SOURCE_DIR}/../shared/spec/examples/${example}.bts)
  if(EXISTS ${spec})
    add_test(NAME samples.${example}_matches_spec
             COMMAND ${CMAKE_COMMAND} -E compare_files ${spec} ${PROJECT_SOURCE_DIR}/samples/${example}.bts)
    if(TARGET btsynth)
      # As written, from the spec folder itself; the trace is re-checked by `check` inside the scripts.
      # The unrealizable example exits 1 (docs/cli.md: a mission reported
      # unrealizable), after running to its end; the others exit 0.
      set(expected_exit 0)
      if(example STREQUAL "unrealizable")
        set(expected_exit 1)
      endif()
      add_test(NAME examples.${example}_runs_as_written
               COMMAND sh -c "\"$0\" ${example}.bts; status=$?; test $status -eq ${expected_exit} || { echo \"exit status $status, expected ${expected_exit}\"; exit 1; }" $<TARGET_FILE:btsynth>
               WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/../shared/spec/examples)
      set_tests_properties(examples.${example}_runs_as_written PROPERTIES FAIL_REGULAR_EXPRESSION "FAIL|VIOLATED|error:")
    endif()
  endif()
endforeach()
