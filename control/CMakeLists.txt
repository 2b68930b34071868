# Controllers: trajectories, joint PD with feedforward, and (later) Cartesian
# control, filters and the safety supervisor. Uses a nominal MuJoCo model of
# its own for inverse dynamics, never the simulated world.
add_library(testbed_control
  joint_trajectory.cc
  joint_pd_controller.cc
  nominal_dynamics.cc)
target_include_directories(testbed_control PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_control PUBLIC testbed_models testbed_mujoco Eigen3::Eigen)
testbed_target_defaults(testbed_control)
