# The simulated world: MuJoCo model of the actual robots, stepping, error
# injection and sensors. Off-screen rendering lives in render/.
add_library(testbed_sim
  world.cc
  integrators.cc
  world_object.cc
  actual_geometry.cc
  model_agreement.cc
  laser_tracker.cc
  vl6180x.cc
  neck_drive.cc
  head_path.cc
  head_motion.cc
  mocap_body.cc
  joint_eccentricity.cc
  contact_force.cc
  robot_dynamics.cc)
target_include_directories(testbed_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_sim PUBLIC testbed_mujoco testbed_models testbed_robot_description
  Eigen3::Eigen)
testbed_target_defaults(testbed_sim)

add_subdirectory(render)
