cmake_minimum_required(VERSION 3.25)

# The version lives in include/pidail/version.h; read it so the two never disagree.
file(STRINGS include/pidail/version.h _pidail_version_lines REGEX "#define PIDAIL_VERSION_(MAJOR|MINOR|PATCH) ")
foreach(_line IN LISTS _pidail_version_lines)
  string(REGEX MATCH "PIDAIL_VERSION_(MAJOR|MINOR|PATCH) ([0-9]+)" _ "${_line}")
  set(_pidail_${CMAKE_MATCH_1} ${CMAKE_MATCH_2})
endforeach()

project(pidail
  VERSION ${_pidail_MAJOR}.${_pidail_MINOR}.${_pidail_PATCH}
  DESCRIPTION "Pruning inconsistent demonstrations for imitation learning"
  LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_C_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(PIDAIL_BUILD_TESTS "Build the test suite" ON)
option(PIDAIL_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(PIDAIL_BUILD_EXAMPLES "Build the example programs" ON)
option(PIDAIL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PIDAIL_FUZZ "Build libFuzzer targets (needs clang)" OFF)

include(GNUInstallDirs)
include(cmake/Warnings.cmake)
include(cmake/Sanitizers.cmake)
include(cmake/Dependencies.cmake)

# Before any add_test: the examples register tests too.
if(PIDAIL_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(src)

if(PIDAIL_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(PIDAIL_BUILD_TESTS)
  add_subdirectory(tests)
endif()

add_subdirectory(docs)
include(cmake/Install.cmake)
