# Off-screen rendering (OSMesa + MuJoCo's renderer + libpng): target testbed_render.
# Linking libOSMesa into the executable is what lets MuJoCo 2.2's GL loader find
# the software renderer, hence PUBLIC.
add_library(testbed_render
  offscreen_gl_context.cc
  offscreen_renderer.cc
  auto_framing.cc
  png_writer.cc
  frame_sequence_writer.cc)
target_include_directories(testbed_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_render PUBLIC
  testbed_sim mujoco::mujoco PkgConfig::OSMESA PNG::PNG Threads::Threads)
testbed_target_defaults(testbed_render)
