# SPDX-License-Identifier: GPL-3.0-or-later
# Fuzzing (README.md). The targets' bodies are a plain library, always built,
# so that tests/robustness replays the corpora and regression inputs in the
# ordinary suite. The libFuzzer executables need -DBTSYNTH_FUZZ=ON and clang:
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja \
#     -DBTSYNTH_SANITIZE=ON -DBTSYNTH_FUZZ=ON -DBTSYNTH_BENCH=OFF
add_library(btsynth_fuzz_targets STATIC FuzzTargets.cpp)
target_include_directories(btsynth_fuzz_targets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(btsynth_fuzz_targets PUBLIC btsynth_interpreter btsynth_check btsynth_lang)

option(BTSYNTH_FUZZ "Build the libFuzzer targets (clang only)" OFF)
if(NOT BTSYNTH_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "BTSYNTH_FUZZ needs clang (libFuzzer); the fuzz targets are not built")
  return()
endif()
if(NOT BTSYNTH_SANITIZE)
  message(WARNING "BTSYNTH_FUZZ without -DBTSYNTH_SANITIZE=ON: the libraries lack ASan and UBSan")
endif()

# Coverage for the fuzzer's guidance, in all the code under test, and the
# asserts on whatever the build type: a failed assert is a bug found.
foreach(lib btsynth_lang btsynth_world btsynth_check ${BTSYNTH_INTERPRETER_LIBS} btsynth_render
            btsynth_fuzz_targets)
  if(TARGET ${lib})
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link -UNDEBUG)
  endif()
endforeach()

# fuzz_<name> runs fuzz<Function>; ctest replays its corpus and regressions.
function(btsynth_fuzz_target name function)
  add_executable(fuzz_${name} FuzzMain.cpp)
  target_compile_definitions(fuzz_${name} PRIVATE BTSYNTH_FUZZ_TARGET=${function})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE btsynth_fuzz_targets)
  set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  endif()
  # -runs=0: execute every input once, fuzz nothing.
  add_test(NAME fuzz.${name}_replays_corpus COMMAND fuzz_${name} -runs=0 -timeout=10 ${inputs})
endfunction()

btsynth_fuzz_target(parser fuzzParser)
btsynth_fuzz_target(interpreter fuzzInterpreter)
btsynth_fuzz_target(trace_check fuzzTraceCheck)
add_custom_target(fuzz_all DEPENDS fuzz_parser fuzz_interpreter fuzz_trace_check)
