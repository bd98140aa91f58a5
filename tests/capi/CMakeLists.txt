# tests/capi: the public C API tested from plain C99, as a host program sees it.
# Each test_*.c is one executable linked against the shared library only
# (never pidail_internal), so it can use nothing but the exported pidail_*
# functions and the public headers.
file(GLOB _pidail_capi_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.c)
foreach(_src IN LISTS _pidail_capi_tests)
  get_filename_component(_name ${_src} NAME_WE)
  set(_target capi_${_name})
  add_executable(${_target} ${_src})
  set_target_properties(${_target} PROPERTIES
    C_STANDARD 99
    C_STANDARD_REQUIRED ON
    C_EXTENSIONS OFF)
  target_compile_options(${_target} PRIVATE -Wall -Wextra -pedantic -Werror)
  target_link_libraries(${_target} PRIVATE pidail Threads::Threads)
  add_test(NAME capi.${_name} COMMAND ${_target})
  # Temporary files go under /tmp (mkdtemp); run where nothing else writes.
  set_tests_properties(capi.${_name} PROPERTIES
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    TIMEOUT 120)
endforeach()

# Every public header compiles alone, as C99 and as C++17, warning-free.
add_test(NAME capi.headers_compile_alone
  COMMAND ${CMAKE_COMMAND}
    -DC_COMPILER=${CMAKE_C_COMPILER}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/headers_compile_alone
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_headers.cmake)

# libpidail.so exports pidail_* and nothing else.
add_test(NAME capi.exports_only_pidail
  COMMAND ${CMAKE_COMMAND}
    -DLIBRARY=$<TARGET_FILE:pidail>
    -DNM=${CMAKE_NM}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.cmake)

# SAC's test computes Pendulum observations with cosf and sinf. Its
# products are small: one OpenBLAS thread is faster on 2 cores, and keeps
# the learning run's time steady beside the other tests.
target_link_libraries(capi_test_sac PRIVATE m)
