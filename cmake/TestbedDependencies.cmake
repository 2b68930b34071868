# All third-party packages come from Debian's archive (scripts/install_deps.sh).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(mujoco 2.2 REQUIRED)
find_package(Ceres 2.1 REQUIRED)
find_package(fcl 0.7 REQUIRED)
find_package(ompl 1.5 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PNG REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(urdfdom REQUIRED)   # URDF in (models/description/urdf_reader.h)
find_package(tinyxml2 REQUIRED)  # the URDF's element lines, for messages
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# OMPL 1.5 exports variables only: wrap them in a target so the rest of the
# build stays target-only.
if(NOT TARGET testbed::ompl)
  add_library(testbed::ompl INTERFACE IMPORTED)
  target_include_directories(testbed::ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(testbed::ompl INTERFACE ${OMPL_LIBRARIES})
endif()

# urdfdom 3.0 exports variables only (its targets are not imported).
if(NOT TARGET testbed::urdfdom)
  add_library(testbed::urdfdom INTERFACE IMPORTED)
  target_include_directories(testbed::urdfdom SYSTEM INTERFACE ${urdfdom_INCLUDE_DIRS})
  target_link_libraries(testbed::urdfdom INTERFACE ${urdfdom_LIBRARIES})
endif()

# yaml-cpp's Debian target name changed across releases.
if(TARGET yaml-cpp::yaml-cpp)
  set(TESTBED_YAML_TARGET yaml-cpp::yaml-cpp)
else()
  set(TESTBED_YAML_TARGET yaml-cpp)
endif()

if(TESTBED_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(TESTBED_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
