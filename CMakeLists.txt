cmake_minimum_required(VERSION 3.25)

# C is required: Debian's VTK config checks its MPI target with the C compiler.
project(LidarBench VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Workbench for LiDAR point clouds: stream, label, run and score algorithms"
        HOMEPAGE_URL "https://example.org/lidarbench")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

if(LB_BUILD_FUZZERS)
  # The fuzz tree builds core (instrumented) and the fuzz targets only.
  set(LB_BUILD_GUI OFF)
  set(LB_BUILD_RENDER OFF)
  set(LB_BUILD_BENCHMARKS OFF)
  set(LB_BUILD_TESTS OFF)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/packaging/cmake")

option(LB_BUILD_TESTS "Build the Qt Test suites" ON)
option(LB_BUILD_GUI "Build the lidarbench GUI and the widgets library" ON)
option(LB_BUILD_RENDER "Build the VTK scene and the OSMesa offscreen renderer" ON)
option(LB_BUILD_BENCHMARKS "Build the benchmark executables (Google Benchmark)" ON)
option(LB_BUILD_FUZZERS "Build libFuzzer targets fuzz_<name> (needs clang-14)" OFF)
option(LB_ENABLE_SANITIZERS "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(LB_WERROR "Treat compiler warnings as errors" OFF)

include(LidarBenchCompiler)
include(LidarBenchDependencies)
include(LidarBenchHelpers)

# Build tree mirrors the install tree so executables find plugins and resources the same way.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(LB_PLUGIN_OUTPUT_DIR "${CMAKE_BINARY_DIR}/lib/lidarbench/plugins")
set(LB_RESOURCE_OUTPUT_DIR "${CMAKE_BINARY_DIR}/share/lidarbench")
include(GNUInstallDirs)
set(LB_INSTALL_PLUGIN_DIR "${CMAKE_INSTALL_LIBDIR}/lidarbench/plugins")
set(LB_INSTALL_RESOURCE_DIR "${CMAKE_INSTALL_DATADIR}/lidarbench")
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

if(LB_BUILD_TESTS OR LB_BUILD_FUZZERS)
  enable_testing()
endif()

add_subdirectory(resources)
add_subdirectory(core)
add_subdirectory(widgets)
add_subdirectory(plugins)
add_subdirectory(translations)
add_subdirectory(app)
if(LB_BUILD_TESTS OR LB_BUILD_FUZZERS OR LB_BUILD_BENCHMARKS)
  add_subdirectory(tests)
endif()
add_subdirectory(packaging)

message(STATUS "")
message(STATUS "LidarBench ${PROJECT_VERSION} configuration:")
foreach(opt LB_BUILD_TESTS LB_BUILD_GUI LB_BUILD_RENDER LB_BUILD_BENCHMARKS LB_BUILD_FUZZERS
            LB_ENABLE_SANITIZERS LB_WERROR CMAKE_BUILD_TYPE CMAKE_CXX_COMPILER_LAUNCHER)
  message(STATUS "  ${opt} = ${${opt}}")
endforeach()
message(STATUS "")
