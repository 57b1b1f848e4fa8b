# SPDX-License-Identifier: GPL-3.0-or-later
# Google Benchmark executables, one per area (bench/README.md). common/ is
# the support library the interpreter benchmarks share (scenarios, the
# literal baselines, memory probes).
foreach(area common world winning agents synthesis tick render endtoend online)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

# A quick run of every interpreter benchmark at tiny sizes, with the
# baseline-equality checks on (a mismatch fails the run): CI's guard that
# the benchmarks still build, run and agree. No timing is asserted.
if(BTSYNTH_TESTS)
  set(_smoke "")
  foreach(t bench_winning bench_agents bench_synthesis bench_tick bench_endtoend bench_online)
    if(TARGET ${t})
      list(APPEND _smoke $<TARGET_FILE:${t}>)
    endif()
  endforeach()
  if(_smoke)
    add_test(NAME bench_smoke
             COMMAND ${CMAKE_COMMAND} -E env BTSYNTH_BENCH_SMOKE=1
                     ${CMAKE_CURRENT_SOURCE_DIR}/smoke.sh ${_smoke})
    set_tests_properties(bench_smoke PROPERTIES TIMEOUT 120 LABELS bench)
  endif()
endif()
