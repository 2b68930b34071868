# The scenario runner: YAML scenarios → world + steps → report.json, frames.
# The only place that knows every module.
# Every .cc below runner/ but the CLI's main.cc: a new step, sensor or report
# file joins the library without being listed here.
file(GLOB_RECURSE runner_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(REMOVE_ITEM runner_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)
add_library(testbed_runner ${runner_sources})
target_include_directories(testbed_runner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_runner PUBLIC
  testbed_sim testbed_render testbed_control testbed_calib testbed_planning
  ${TESTBED_YAML_TARGET} nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(testbed_runner PRIVATE TESTBED_VERSION="${PROJECT_VERSION}")
# The git revision for provenance.json, refreshed on every build.
set(TESTBED_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(testbed_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUT=${TESTBED_GENERATED_DIR}/git_revision.h -P ${PROJECT_SOURCE_DIR}/cmake/GitRevision.cmake
  BYPRODUCTS ${TESTBED_GENERATED_DIR}/git_revision.h)
add_dependencies(testbed_runner testbed_git_revision)
target_include_directories(testbed_runner PRIVATE ${TESTBED_GENERATED_DIR})
# The report page's plots: Debian's libjs-chart.js, copied beside each page.
find_file(TESTBED_CHART_JS chart.min.js PATHS /usr/share/javascript/chart.js NO_DEFAULT_PATH
          DOC "Chart.js (UMD build) copied beside every report page")
if(TESTBED_CHART_JS)
  set_source_files_properties(report/report_page.cc PROPERTIES
    COMPILE_DEFINITIONS TESTBED_CHART_JS="${TESTBED_CHART_JS}")
else()
  message(WARNING "chart.min.js not found (Debian package libjs-chart.js): report pages get no plots")
endif()
testbed_target_defaults(testbed_runner)
if(TESTBED_BUILD_FUZZERS)
  # Coverage feedback for the fuzzer from the code it explores (the loader and
  # validator live here); the rest of the build stays uninstrumented for speed.
  target_compile_options(testbed_runner PRIVATE -fsanitize=fuzzer-no-link)
endif()

add_executable(testbed main.cc)
target_link_libraries(testbed PRIVATE testbed_runner CLI11::CLI11)
target_compile_definitions(testbed PRIVATE TESTBED_VERSION="${PROJECT_VERSION}")
set_target_properties(testbed PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
testbed_target_defaults(testbed)
