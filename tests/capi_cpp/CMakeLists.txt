# GoogleTest unit tests of the C API's C++ plumbing: the exception barrier
# (src/capi/barrier.hpp) and the def-struct helpers (src/capi/defs.hpp). The
# shims live in the shared library, not in pidail_internal, so each test
# compiles the capi sources it needs (the barrier and the thread-local last
# error) into its own executable. Also the caller-sized output and callback
# structs (src/capi/outputs.hpp).
pidail_add_gtests_in_directory()
foreach(_test IN ITEMS test_capi_cpp_barrier_test test_capi_cpp_defs_test test_capi_cpp_outputs_test)
  target_sources(${_test} PRIVATE
    ${PROJECT_SOURCE_DIR}/src/capi/barrier.cpp
    ${PROJECT_SOURCE_DIR}/src/capi/base_api.cpp)
endforeach()
