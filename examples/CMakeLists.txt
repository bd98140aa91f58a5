# Small complete programs over the public C API; each is also run by ctest.
add_executable(dataset_roundtrip c/dataset_roundtrip.c)
target_link_libraries(dataset_roundtrip PRIVATE pidail)
target_compile_options(dataset_roundtrip PRIVATE -Wall -Wextra -pedantic -Werror)

if(PIDAIL_BUILD_TESTS)
  foreach(_kind discrete continuous)
    set(_file ${CMAKE_CURRENT_BINARY_DIR}/roundtrip-${_kind}.npz)
    add_test(NAME examples.dataset_roundtrip_${_kind}_write COMMAND dataset_roundtrip write ${_kind} ${_file})
    add_test(NAME examples.dataset_roundtrip_${_kind}_check COMMAND dataset_roundtrip check ${_kind} ${_file})
    set_tests_properties(examples.dataset_roundtrip_${_kind}_write PROPERTIES FIXTURES_SETUP roundtrip_${_kind})
    set_tests_properties(examples.dataset_roundtrip_${_kind}_check PROPERTIES FIXTURES_REQUIRED roundtrip_${_kind})
  endforeach()
endif()
