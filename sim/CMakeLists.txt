# The simulated world: MuJoCo model of the actual robots, stepping, error
# injection and sensors. Off-screen rendering lives in render/.
# Every .cc of this folder (render/ is its own target): a new sensor or error
# model joins the library without being listed here.
file(GLOB sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(testbed_sim ${sim_sources})
target_include_directories(testbed_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_sim PUBLIC testbed_mujoco testbed_models testbed_robot_description
  Eigen3::Eigen)
testbed_target_defaults(testbed_sim)

add_subdirectory(render)
