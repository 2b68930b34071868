# Kinematic chains and robot descriptions (Eigen only). The MJCF files beside
# this one are data: the simulator loads them at run time.
add_library(testbed_models
  kinematics/elementary_transforms.cc
  kinematics/kinematic_chain.cc
  kinematics/robot_catalog.cc
  kinematics/camera_platform.cc)
target_include_directories(testbed_models PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_models PUBLIC Eigen3::Eigen)
target_compile_definitions(testbed_models PUBLIC
  TESTBED_MODELS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
testbed_target_defaults(testbed_models)
