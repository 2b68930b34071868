# Google Benchmark programs, one per file; not part of ctest (speed is
# measured here, never in unit tests).
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE testbed_runner testbed_sim testbed_render testbed_control
                                        benchmark::benchmark benchmark::benchmark_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  testbed_target_defaults(${name})
endforeach()
