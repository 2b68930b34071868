# A walled estimator that links the simulated world: configuring must fail
# (truth_wall_test.sh; with -DLINK_WORLD=OFF it must succeed).
cmake_minimum_required(VERSION 3.22)
project(truth_wall_link_probe LANGUAGES CXX)
include(${TESTBED_CMAKE_DIR}/TestbedTruthWall.cmake)
testbed_walled_library(testbed_sim FOLDER sim SOURCES world.cc)
testbed_walled_library(testbed_calib FOLDER calib SOURCES estimate.cc)
if(LINK_WORLD)
  target_link_libraries(testbed_calib PRIVATE testbed_sim)
endif()
testbed_check_walls()
