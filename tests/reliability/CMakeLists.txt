# Reliability (issue 9): crash-safe labels, the bad-input matrix of the CLI, the live path under load and
# the security rules. Fuzz smoke: ../fuzz/smoke.cmake; sanitizers: packaging/sanitize.sh.
add_executable(label_save_child label_save_child.cpp)
target_link_libraries(label_save_child PRIVATE lidarbench_core lb_warnings)
set_target_properties(label_save_child PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tests")

lb_add_qt_test(NAME test_crash_safety SOURCES test_crash_safety.cpp LABELS label TIMEOUT 600)
add_dependencies(test_crash_safety label_save_child)

# The bad-input matrix of the README: lidarbench-cli on malformed inputs of every kind (label cli).
lb_add_qt_test(NAME test_bad_input SOURCES test_bad_input.cpp LABELS cli LIBRARIES Qt6::Network PkgConfig::LB_SQLITE3
               TIMEOUT 600)
target_include_directories(test_bad_input PRIVATE "${PROJECT_SOURCE_DIR}/core/src")
add_dependencies(test_bad_input lidarbench-cli)
get_property(lb_plugin_targets GLOBAL PROPERTY LB_PLUGIN_TARGETS)
if(lb_plugin_targets)
  add_dependencies(test_bad_input ${lb_plugin_targets})
endif()

# The live path under load: 60 s (label long) and a 10 s version in the default suite (label velodyne).
lb_add_qt_test(NAME test_live_soak SOURCES test_live_soak.cpp LABELS long TIMEOUT 600)
set_property(TEST test_live_soak APPEND PROPERTY ENVIRONMENT "LB_SOAK_SECONDS=60")
add_test(NAME test_live_soak_short COMMAND test_live_soak)
get_test_property(test_live_soak ENVIRONMENT lb_soak_env)
list(FILTER lb_soak_env EXCLUDE REGEX "^LB_SOAK_SECONDS=")
set_tests_properties(test_live_soak_short PROPERTIES LABELS velodyne TIMEOUT 300
                     ENVIRONMENT "${lb_soak_env};LB_SOAK_SECONDS=10")
if(lb_plugin_targets)
  add_dependencies(test_live_soak ${lb_plugin_targets})
endif()

# Security notes of the README: bind address, sender filter, plugin search path, data-only files.
lb_add_qt_test(NAME test_security SOURCES test_security.cpp LABELS velodyne)
add_dependencies(test_security lidarbench-cli)
if(TARGET lb_test_plugin_objects)
  add_dependencies(test_security lb_test_plugin_objects)
endif()

# Regressions found by the fuzzers (label sim: they are parser and builder bugs).
lb_add_qt_test(NAME test_regressions SOURCES test_regressions.cpp LABELS sim)
