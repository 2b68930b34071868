# Calibration: the complete/irreducible geometric model and its identification
# Jacobian, design of experiments, Ceres identification; (later) the circle
# point method and eccentricities.
testbed_walled_library(testbed_calib FOLDER calib SEES models SOURCES
  geometric_model.cc
  gravity_load.cc
  identification.cc
  pose_selection.cc
  d_optimal_design.cc
  test_pose_design.cc
  stacked_blocks.cc
  circle_point.cc
  eccentricity.cc
  eccentricity_criterion.cc
  eccentricity_pair_criterion.cc
  eccentricity_point_criterion.cc
  solver_summary.cc
  circle_point_monte_carlo.cc
  observability.cc
  tracker_readings.cc
  circle_point_readings.cc
  circle_point_pipeline.cc
  elastostatic_calibration.cc
  compliance_readings.cc
  registered_identification.cc)
target_link_libraries(testbed_calib PUBLIC testbed_models Ceres::ceres Eigen3::Eigen)
testbed_target_defaults(testbed_calib)
# Bit-identical products on every CPU: the multi-versioned kernel fuses
# exactly where it says so (calib/stacked_blocks.h).
set_source_files_properties(${TESTBED_VIEW_testbed_calib}/stacked_blocks.cc PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
if(TESTBED_BUILD_FUZZERS)
  # The readings parsers are what the readings fuzzer explores
  # (tests/fuzz/readings_fuzz_target.cc): coverage for them alone.
  set_source_files_properties(${TESTBED_VIEW_testbed_calib}/tracker_readings.cc
                              ${TESTBED_VIEW_testbed_calib}/circle_point_readings.cc
                              ${TESTBED_VIEW_testbed_calib}/compliance_readings.cc
                              PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
endif()
