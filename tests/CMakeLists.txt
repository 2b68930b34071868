include(GoogleTest)

# One test binary per module (tests/<module>/*_test.cc), discovered by ctest.
function(testbed_add_module_tests module)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cc)
  if(NOT sources)
    return()
  endif()
  set(target ${module}_test)
  add_executable(${target} ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/test_helpers.cc)
  target_link_libraries(${target} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE
    TESTBED_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/${module}/data"
    TESTBED_CLI_PATH="$<TARGET_FILE:testbed>"
    TESTBED_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios")
  testbed_target_defaults(${target})
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ${module})
endfunction()

testbed_add_module_tests(models testbed_models testbed_sim)
testbed_add_module_tests(sim testbed_sim testbed_render)
testbed_add_module_tests(control testbed_control testbed_sim)
testbed_add_module_tests(planning testbed_planning testbed_sim)
testbed_add_module_tests(calib testbed_calib testbed_sim)
testbed_add_module_tests(runner testbed_runner)

# `run --video` end to end (label video; skips itself without ffmpeg).
testbed_add_module_tests(video testbed_runner)

# The CLI tests run the built `testbed` binary.
foreach(cli_test runner_test video_test)
  if(TARGET ${cli_test})
    add_dependencies(${cli_test} testbed)
  endif()
endforeach()

# The fuzz targets and their regression replays (tests/fuzz/).
add_subdirectory(fuzz)

# The dependency rule: estimators and controllers cannot include the
# simulated world or the injected truth (so asking for the truth would not
# compile).
add_test(NAME layering COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.sh)
set_tests_properties(layering PROPERTIES LABELS layering)
# ... and the check itself catches every spelling of a forbidden include.
add_test(NAME layering_catches_bypasses COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_layering_test.sh)
set_tests_properties(layering_catches_bypasses PROPERTIES LABELS layering)
# ... and the build itself refuses them: probes compiled as files of calib/,
# planning/ and control/ through those libraries' include views.
set(truth_wall_probes calib_angle_brackets calib_parent_segment planning_through_own_folder
    control_sensor control_spaces control_allowed)
foreach(probe IN LISTS truth_wall_probes)
  string(REGEX MATCH "^[a-z]+" folder ${probe})
  set(sees models)
  if(NOT folder STREQUAL "calib")
    list(APPEND sees mujoco_adapter)
  endif()
  testbed_walled_library(truth_wall_probe_${probe} FOLDER ${folder} SEES ${sees}
                         SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/truth_wall/${probe}.cc EXCLUDE_FROM_ALL)
  target_link_libraries(truth_wall_probe_${probe} PRIVATE Eigen3::Eigen mujoco::mujoco)
endforeach()
add_test(NAME truth_wall COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/truth_wall/truth_wall_test.sh
         ${CMAKE_BINARY_DIR})
# It runs the build tool on this tree: no other test may at the same time.
set_tests_properties(truth_wall PROPERTIES LABELS layering RESOURCE_LOCK build_tree)
# The contributor guide's picture of the targets is the build's own graph.
add_test(NAME architecture_graph
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/architecture_graph.sh --check ${CMAKE_BINARY_DIR})
set_tests_properties(architecture_graph PROPERTIES LABELS layering RESOURCE_LOCK build_tree)

# Every scenario file is a regression test of its own expectations: it must
# run headless and meet every bound (exit 0). Label "scenario".
file(GLOB scenario_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.yaml)
foreach(scenario ${scenario_files})
  get_filename_component(scenario_name ${scenario} NAME_WE)
  add_test(NAME scenario_${scenario_name}
           COMMAND testbed run --no-render --out ${CMAKE_BINARY_DIR}/scenario_runs/${scenario_name}
                   ${scenario})
  set_tests_properties(scenario_${scenario_name} PROPERTIES LABELS scenario TIMEOUT 900)
endforeach()

# The report page in headless Chromium (tests/browser/): every plot drawn,
# no console output, a screenshot kept in browser_test/. Label "browser".
add_test(NAME browser_report_page
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/browser/report_page_test.sh $<TARGET_FILE:testbed>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/browser_test)
set_tests_properties(browser_report_page PROPERTIES LABELS browser TIMEOUT 300
                     SKIP_RETURN_CODE 77)

# `cmake --install` into a temporary prefix; the installed binary reads its
# own data (tests/install/). Label "install".
add_test(NAME installed_testbed
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/installed_testbed_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties(installed_testbed PROPERTIES LABELS install TIMEOUT 120)

# The installed scripts/slurm/ and testbed on a real single-node Slurm started
# by the test itself (slurm-wlm and munge from scripts/install_deps.sh); the
# package check runs it on the installed .deb. Labels "slurm" and "scenario"
# (a heavy run: `-LE scenario` skips it with the scenario files).
add_test(NAME slurm_study
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_study_test.sh --install ${PROJECT_BINARY_DIR})
set_tests_properties(slurm_study PROPERTIES LABELS "slurm;scenario" TIMEOUT 900 SKIP_RETURN_CODE 77)

# The container image (Containerfile, scripts/container.sh): Debian 12 from
# debootstrap, the testbed installed from its package, two scenarios run
# inside. Label "container": not in the default preset (it needs podman,
# runc and debootstrap from `scripts/install_deps.sh container`, and about a
# minute); CI runs it with `ctest --preset container`. Skips (77) where
# podman cannot run a container.
add_test(NAME container_image COMMAND ${PROJECT_SOURCE_DIR}/scripts/container.sh --check
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(container_image PROPERTIES LABELS "container" TIMEOUT 1200 SKIP_RETURN_CODE 77)

# Scenario files of earlier versions (tests/compat/<date>_<commit>/) must keep
# running: validate, run to their verdicts (tests/compat/README.md). Labels
# "compat" and "scenario" (heavy: `-LE scenario` skips them).
file(GLOB compat_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/compat/*/scenarios/*.yaml)
foreach(compat ${compat_files})
  get_filename_component(compat_name ${compat} NAME_WE)
  get_filename_component(compat_version ${compat} DIRECTORY)
  get_filename_component(compat_version ${compat_version} DIRECTORY)
  get_filename_component(compat_version ${compat_version} NAME)
  add_test(NAME compat_${compat_version}_${compat_name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/compat/compat_test.sh $<TARGET_FILE:testbed> ${compat}
                   ${CMAKE_BINARY_DIR}/compat_runs/${compat_version}_${compat_name})
  set_tests_properties(compat_${compat_version}_${compat_name} PROPERTIES LABELS "compat;scenario"
                       TIMEOUT 600)
endforeach()
