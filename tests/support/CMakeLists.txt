# Helpers for the test suites: test-data lookup, temporary dirs, running the CLI.
add_library(lb_test_support STATIC test_support.cpp)
target_include_directories(lb_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lb_test_support PUBLIC lidarbench_core Qt6::Core Qt6::Test PRIVATE lb_warnings)
target_compile_definitions(lb_test_support PUBLIC
  LB_TEST_BINARY_DIR="${CMAKE_BINARY_DIR}" LB_TEST_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  LB_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data")
