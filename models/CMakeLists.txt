# Kinematic chains and robot descriptions (Eigen only). The MJCF files beside
# this one are data: the simulator loads them at run time.
testbed_walled_library(testbed_models FOLDER models SOURCES
  kinematics/elementary_transforms.cc
  kinematics/kinematic_chain.cc
  kinematics/camera_platform.cc
  kinematics/head_shape.cc
  dynamics/rigid_body.cc
  instruments/laser_tracker_datasheet.cc
  description/shortest_decimal.cc
  description/readings_csv.cc)
target_link_libraries(testbed_models PUBLIC Eigen3::Eigen)
target_compile_definitions(testbed_models PUBLIC
  TESTBED_MODELS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
testbed_target_defaults(testbed_models)

# The robot description files (robots/*.yaml) and the catalog that serves
# them: the only place models touch YAML.
testbed_walled_library(testbed_robot_description FOLDER models SOURCES
  description/yaml_fields.cc
  description/text_file.cc
  description/data_directory.cc
  description/element_names.cc
  description/robot_file.cc
  description/robot_file_writer.cc
  description/urdf_writer.cc
  description/urdf_reader.cc
  description/mjcf_writer.cc
  description/robot_catalog.cc)
target_link_libraries(testbed_robot_description PUBLIC testbed_models Eigen3::Eigen
  PRIVATE ${TESTBED_YAML_TARGET} testbed::urdfdom tinyxml2::tinyxml2)
testbed_target_defaults(testbed_robot_description)
if(TESTBED_BUILD_FUZZERS)
  # Robot description files are read by the scenario loader the fuzzer explores,
  # readings files by the readings fuzzer.
  target_compile_options(testbed_robot_description PRIVATE -fsanitize=fuzzer-no-link)
  set_source_files_properties(${TESTBED_VIEW_testbed_models}/description/readings_csv.cc
                              PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
endif()
