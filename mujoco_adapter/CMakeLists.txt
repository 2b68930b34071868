# The MuJoCo adapter (owning handles, error handlers, model loading and its
# cache, inertia and pose conversions): shared by the simulated world and by
# the planners and controllers that keep a nominal model of their own. It
# knows MuJoCo and models/ only, never the simulated world.
testbed_walled_library(testbed_mujoco FOLDER mujoco_adapter SEES models SOURCES
  mujoco_handles.cc
  mujoco_inertia.cc
  model_cache.cc)
target_link_libraries(testbed_mujoco PUBLIC testbed_models mujoco::mujoco Eigen3::Eigen)
testbed_target_defaults(testbed_mujoco)
