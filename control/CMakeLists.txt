# Controllers: trajectories, joint PD with feedforward, and (later) Cartesian
# control, filters and the safety supervisor. Uses a nominal MuJoCo model of
# its own for inverse dynamics, never the simulated world.
testbed_walled_library(testbed_control FOLDER control SEES models mujoco_adapter SOURCES
  joint_trajectory.cc
  joint_pd_controller.cc
  nominal_dynamics.cc
  momentum_observer.cc
  median_filter.cc
  axis_kalman.cc
  discrete_pd.cc
  quaternion_error.cc
  pseudo_inverse.cc
  damped_least_squares.cc
  saturated_resolver.cc
  tof_pose.cc
  head_shape_fit.cc
  safety_supervisor.cc
  safety_guard.cc
  head_approach.cc
  tolerance_band.cc
  head_follow_controller.cc
  tof_readings.cc)
target_link_libraries(testbed_control PUBLIC testbed_models testbed_mujoco Eigen3::Eigen)
testbed_target_defaults(testbed_control)
if(TESTBED_BUILD_FUZZERS)
  # The ToF readings parser is explored by the readings fuzzer
  # (tests/fuzz/readings_fuzz_target.cc): coverage for it alone.
  set_source_files_properties(${TESTBED_VIEW_testbed_control}/tof_readings.cc
                              PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
endif()
