cmake_minimum_required(VERSION 3.25)
project(liondance VERSION 0.1.0 DESCRIPTION "Lion dance on poles: planner, animator, path tracer"
        LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(LIONDANCE_WERROR "Treat compiler warnings as errors (CI builds)" OFF)
option(LIONDANCE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(LIONDANCE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

include(cmake/Dependencies.cmake)
include(cmake/Warnings.cmake)
include(cmake/Sanitizers.cmake)

add_subdirectory(core)
add_subdirectory(planner)
add_subdirectory(anim)
add_subdirectory(render)
add_subdirectory(shot)
add_subdirectory(compare)
add_subdirectory(pipeline)
add_subdirectory(farm)
add_subdirectory(cli)

if(LIONDANCE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LIONDANCE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
