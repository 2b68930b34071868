# The fuzz targets (<name>_fuzz_target.cc, one per input format), each in two
# drivers:
# - <name>_fuzz_replay, in every build: runs the target once over its
#   regression files and seeds, as the ctest <name>_fuzz_regressions (label
#   "fuzz"), so a finding stays fixed under GCC too;
# - <name>_fuzzer, with TESTBED_BUILD_FUZZERS (Clang, the "asan" preset):
#   the libFuzzer binary that scripts/fuzz.sh runs.
# Regression files: regressions/<name>/ (the scenario target's are
# regressions/*.yaml); seeds written for a target: seeds/<name>/.
if(TESTBED_BUILD_FUZZERS AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "TESTBED_BUILD_FUZZERS needs Clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}")
endif()

function(testbed_add_fuzz_driver target source)
  add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/${source}
                 ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_support.cc ${ARGN})
  target_link_libraries(${target} PRIVATE testbed_runner)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE TESTBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  testbed_target_defaults(${target})
endfunction()

# testbed_add_fuzz_target(NAME INPUTS glob...): both drivers of
# NAME_fuzz_target.cc and the ctest replaying INPUTS (globs).
function(testbed_add_fuzz_target name)
  file(GLOB inputs CONFIGURE_DEPENDS ${ARGN})
  testbed_add_fuzz_driver(${name}_fuzz_replay ${name}_fuzz_target.cc
                          ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cc)
  add_test(NAME ${name}_fuzz_regressions COMMAND ${name}_fuzz_replay ${inputs})
  # A hang (say, an input that expands without end) fails instead of stalling CI.
  set_tests_properties(${name}_fuzz_regressions PROPERTIES LABELS fuzz TIMEOUT 120)
  if(TESTBED_BUILD_FUZZERS)
    testbed_add_fuzz_driver(${name}_fuzzer ${name}_fuzz_target.cc)
    target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  endif()
endfunction()

set(here ${CMAKE_CURRENT_SOURCE_DIR})
testbed_add_fuzz_target(scenario ${here}/regressions/*.yaml ${PROJECT_SOURCE_DIR}/scenarios/*.yaml)
testbed_add_fuzz_target(readings ${here}/regressions/readings/*.csv
                        ${PROJECT_SOURCE_DIR}/scenarios/data/*.csv)
testbed_add_fuzz_target(description ${here}/regressions/description/*.yaml
                        ${PROJECT_SOURCE_DIR}/models/robots/*.yaml
                        ${PROJECT_SOURCE_DIR}/examples/robots/*/*.yaml
                        ${PROJECT_SOURCE_DIR}/tests/models/data/*.yaml
                        ${PROJECT_SOURCE_DIR}/tests/models/data/urdf/*.yaml)
testbed_add_fuzz_target(urdf ${here}/regressions/urdf/*.urdf ${PROJECT_SOURCE_DIR}/examples/robots/*/*.urdf
                        ${PROJECT_SOURCE_DIR}/tests/models/data/urdf/*.urdf)
testbed_add_fuzz_target(report ${here}/regressions/report/*.json ${here}/seeds/report/*.json)
testbed_add_fuzz_target(partial ${here}/regressions/partial/*.json ${here}/seeds/partial/*.json)
testbed_add_fuzz_target(overrides ${here}/regressions/overrides/*.txt ${here}/seeds/overrides/*.txt)
