# The scenario runner: YAML scenarios → world + steps → report.json, frames.
# The only place that knows every module.
add_library(testbed_runner
  scenario/scenario_error.cc
  scenario/yaml_reader.cc
  scenario/key_docs.cc
  scenario/docs/scenario_docs.cc
  steps/docs/calibrate_compliance_docs.cc
  steps/docs/calibrate_geometry_docs.cc
  steps/docs/circle_point_calibration_docs.cc
  steps/docs/execute_trajectory_docs.cc
  steps/docs/follow_head_docs.cc
  steps/docs/identify_eccentricity_docs.cc
  steps/docs/plan_joint_path_docs.cc
  steps/docs/render_docs.cc
  steps/docs/summarize_metrics_docs.cc
  steps/docs/track_joint_trajectory_docs.cc
  world/docs/joint_eccentricity_docs.cc
  world/docs/laser_tracker_docs.cc
  world/docs/robot_dynamics_docs.cc
  world/docs/robot_geometry_docs.cc
  scenario/scenario_loader.cc
  scenario/renamed_metrics.cc
  scenario/scenario_document.cc
  scenario/source_map.cc
  scenario/identifiers.cc
  scenario/scenario_fields.cc
  scenario/scenario_robots.cc
  steps/step_types.cc
  steps/render_settings_parse.cc
  steps/track_joint_trajectory_step.cc
  steps/circle_point_step.cc
  steps/circle_point_parse.cc
  steps/identify_eccentricity_step.cc
  steps/calibrate_geometry_step.cc
  steps/calibrate_compliance_step.cc
  steps/summarize_metrics_step.cc
  steps/calibration/candidate_poses.cc
  steps/calibration/model_export.cc
  steps/calibration/geometry_outputs.cc
  steps/calibration/geometry_from_readings.cc
  steps/calibration/pose_tour.cc
  steps/calibration/circle_point_series.cc
  steps/calibration/circle_point_protocol.cc
  steps/calibration/circle_point_report.cc
  steps/calibration/seed_002_tables.cc
  steps/calibration/readings_file.cc
  steps/calibration/measurement_frames.cc
  steps/plan_joint_path_step.cc
  steps/execute_trajectory_step.cc
  steps/follow_head_step.cc
  steps/follow_head_parse.cc
  steps/follow_head_scores.cc
  run/robot_servo.cc
  run/frame_recorder.cc
  run/video_encoder.cc
  run/run_context.cc
  run/random_streams.cc
  run/progress.cc
  run/scenario_runner.cc
  run/output_lock.cc
  run/interrupt.cc
  run/monte_carlo.cc
  run/study.cc
  run/study_runner.cc
  run/partial_result.cc
  report/report.cc
  report/junit.cc
  report/run_summary.cc
  report/baseline_compare.cc
  report/provenance.cc
  report/planner_benchmark.cc
  report/series.cc
  report/joint_tracking_series.cc
  report/report_page.cc
  report/html.cc
  report/run_index.cc
  report/describe.cc
  report/describe_cameras.cc
  report/generated_docs.cc
  world/world_feature_types.cc
  world/truth.cc
  world/simulated_robot.cc
  score/tracking_scores.cc
  score/workspace_scores.cc
  score/circle_point_scores.cc
  world/laser_tracker_sensor.cc
  world/robot_geometry_errors.cc
  world/joint_eccentricity_errors.cc
  world/robot_dynamics_errors.cc)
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
