cmake_minimum_required(VERSION 3.22)
project(robotics_testbed VERSION 0.1.0 LANGUAGES C CXX)

option(TESTBED_WERROR "Treat warnings in the testbed's own code as errors" ON)
option(TESTBED_BUILD_TESTS "Build the GoogleTest suites" ON)
option(TESTBED_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# libFuzzer targets (tests/fuzz/): Clang only; the "asan" preset turns it on.
option(TESTBED_BUILD_FUZZERS "Build the libFuzzer targets (Clang)" OFF)

set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(TestbedDependencies)
include(TestbedWarnings)
include(TestbedTruthWall)

# Where the bundled MJCF models and scenarios live; the CLI also resolves paths
# relative to each scenario file, so this is only the default.
set(TESTBED_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(models)
add_subdirectory(mujoco_adapter)
add_subdirectory(sim)
add_subdirectory(control)
add_subdirectory(calib)
add_subdirectory(planning)
add_subdirectory(runner)
# calib/, planning/ and control/ link nothing beyond the folders they see.
testbed_check_walls()

if(TESTBED_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TESTBED_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# `cmake --install build --prefix P`: P/bin/testbed and its data under
# P/share/testbed (models: the MJCF scenes and robots/ description files;
# scenarios; examples; slurm: the cluster scripts), which the installed
# binary reads instead of this source tree (models/description/data_directory.h).
include(GNUInstallDirs)
install(TARGETS testbed RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/testbed/models
        FILES_MATCHING PATTERN "*.xml" PATTERN "*.yaml" PATTERN "README.md"
        PATTERN "kinematics" EXCLUDE PATTERN "description" EXCLUDE PATTERN "tools" EXCLUDE)
install(DIRECTORY scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/testbed/scenarios)
install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/testbed/examples)
install(PROGRAMS scripts/slurm/submit.sh scripts/slurm/resubmit.sh scripts/slurm/shard.sbatch
                 scripts/slurm/merge.sbatch DESTINATION ${CMAKE_INSTALL_DATADIR}/testbed/slurm)

# A Debian package of that install (`cpack --config build/CPackConfig.cmake`,
# scripts/package.sh): /usr/bin/testbed and /usr/share/testbed/, its
# Depends: from the binary's shared libraries (dpkg-shlibdeps) plus the
# report page's Chart.js.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME testbed)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "physics-simulation testbed: robot calibration, planning and control scored against the truth")
set(CPACK_PACKAGE_CONTACT "robotics testbed <testbed@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libjs-chart.js")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "ffmpeg")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_PACKAGE_DIRECTORY ${PROJECT_BINARY_DIR}/package)
include(CPack)
