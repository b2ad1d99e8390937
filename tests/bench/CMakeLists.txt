# Benchmarks (Google Benchmark): every bench_<name>.cpp here becomes the executable bench_<name> in
# build/bench/. They are never tests: run them by hand, e.g. build/bench/bench_io --benchmark_min_time=2.
file(GLOB LB_BENCH_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp")
foreach(src IN LISTS LB_BENCH_SOURCES)
  get_filename_component(name "${src}" NAME_WE)
  add_executable(${name} "${src}")
  target_link_libraries(${name} PRIVATE lidarbench_core lb_test_support benchmark::benchmark lb_warnings)
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/core/src")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bench")
endforeach()
# bench_plugins loads the built plugins from the build tree.
if(TARGET bench_plugins)
  get_property(lb_plugin_targets GLOBAL PROPERTY LB_PLUGIN_TARGETS)
  add_dependencies(bench_plugins ${lb_plugin_targets})
endif()
if(TARGET bench_ground)
  get_property(lb_plugin_targets GLOBAL PROPERTY LB_PLUGIN_TARGETS)
  add_dependencies(bench_ground ${lb_plugin_targets})
endif()
