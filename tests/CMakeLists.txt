# The test suite: GoogleTest for the internals (mirroring src/), plain C for
# the public API, replays of the fuzz corpus, and interoperability checks
# against numpy and h5py.
include(GoogleTest)

# Where committed fixture files live, for tests that read them.
set(PIDAIL_FIXTURES_DIR ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)

# One GoogleTest executable per *_test.cpp file in the calling directory,
# linked against the internal library; each TEST becomes its own ctest entry.
function(pidail_add_gtests_in_directory)
  file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  file(RELATIVE_PATH _rel ${PROJECT_SOURCE_DIR}/tests ${CMAKE_CURRENT_SOURCE_DIR})
  string(REPLACE "/" "_" _prefix "${_rel}")
  foreach(_src IN LISTS _tests)
    get_filename_component(_name ${_src} NAME_WE)
    set(_target test_${_prefix}_${_name})
    add_executable(${_target} ${_src})
    target_link_libraries(${_target} PRIVATE pidail_internal pidail_warnings GTest::gtest_main GTest::gmock)
    target_compile_definitions(${_target} PRIVATE PIDAIL_FIXTURES_DIR="${PIDAIL_FIXTURES_DIR}")
    gtest_discover_tests(${_target} TEST_PREFIX "${_prefix}." DISCOVERY_TIMEOUT 60
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endforeach()
endfunction()

add_subdirectory(core)
add_subdirectory(data)
add_subdirectory(cluster)
add_subdirectory(prune)
add_subdirectory(env)
add_subdirectory(demo)
add_subdirectory(nn)
add_subdirectory(learn)
add_subdirectory(experiment)
add_subdirectory(capi)
add_subdirectory(capi_cpp)
add_subdirectory(fuzz)
add_subdirectory(interop)
add_subdirectory(cli)
add_subdirectory(install)
add_subdirectory(bindings)
add_subdirectory(abi)
add_subdirectory(compare/legged)
if(PIDAIL_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
