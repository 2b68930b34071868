# Planning: IK, FCL collision world, OMPL planners, shortcutting, Bézier
# smoothing, time parameterization (seed 001's planning part). Reads the
# robot's collision geometry from a compiled nominal MuJoCo model, hence
# testbed_mujoco; it never sees the simulated world.
testbed_walled_library(testbed_planning FOLDER planning SEES models mujoco_adapter SOURCES
  collision_world.cc
  inverse_kinematics.cc
  joint_space_planner.cc
  planner_factory.cc
  benchmark_log.cc
  path_postprocessing.cc
  seed_task.cc
  time_parameterization.cc
  motion_pipeline.cc)
target_link_libraries(testbed_planning PUBLIC testbed_models testbed_robot_description
  testbed_mujoco testbed::ompl fcl Eigen3::Eigen)
testbed_target_defaults(testbed_planning)
