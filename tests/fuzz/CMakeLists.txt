# The fuzz targets, each in two drivers:
# - <name>_fuzz_replay, in every build: runs the target once over its
#   regression files and seeds, as a ctest (label "fuzz"), so a finding
#   stays fixed under GCC too;
# - <name>_fuzzer, with TESTBED_BUILD_FUZZERS (Clang, the "asan" preset):
#   the libFuzzer binary that scripts/fuzz.sh runs.
# Targets: scenario (the scenario loader and validator, scenario_fuzz_target.cc)
# and readings (the tracker readings parser, readings_fuzz_target.cc).
function(testbed_add_fuzz_driver target source)
  add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/${source} ${ARGN})
  target_link_libraries(${target} PRIVATE testbed_runner)
  target_compile_definitions(${target} PRIVATE TESTBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  testbed_target_defaults(${target})
endfunction()

testbed_add_fuzz_driver(scenario_fuzz_replay scenario_fuzz_target.cc
                        ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cc)
file(GLOB fuzz_regressions CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/*.yaml)
file(GLOB fuzz_seeds CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.yaml)
add_test(NAME fuzz_regressions COMMAND scenario_fuzz_replay ${fuzz_regressions} ${fuzz_seeds})
# A hang (say, an input that expands without end) fails instead of stalling CI.
set_tests_properties(fuzz_regressions PROPERTIES LABELS fuzz TIMEOUT 120)

testbed_add_fuzz_driver(readings_fuzz_replay readings_fuzz_target.cc
                        ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cc)
file(GLOB readings_regressions CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/regressions/readings/*.csv)
file(GLOB readings_seeds CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/data/*.csv)
add_test(NAME readings_fuzz_regressions
         COMMAND readings_fuzz_replay ${readings_regressions} ${readings_seeds})
set_tests_properties(readings_fuzz_regressions PROPERTIES LABELS fuzz TIMEOUT 120)

if(TESTBED_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TESTBED_BUILD_FUZZERS needs Clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  testbed_add_fuzz_driver(scenario_fuzzer scenario_fuzz_target.cc)
  target_link_options(scenario_fuzzer PRIVATE -fsanitize=fuzzer)
  testbed_add_fuzz_driver(readings_fuzzer readings_fuzz_target.cc)
  target_link_options(readings_fuzzer PRIVATE -fsanitize=fuzzer)
endif()
