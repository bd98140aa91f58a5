# Interoperability with Debian's numpy (and h5py): files cross in both directions.
if(TARGET dataset_roundtrip)
  if(PIDAIL_PYTHON)
    add_test(NAME interop.numpy_roundtrip
      COMMAND ${PIDAIL_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/numpy_roundtrip.py
              --example $<TARGET_FILE:dataset_roundtrip> --workdir ${CMAKE_CURRENT_BINARY_DIR}/numpy)
  else()
    # No Python on this machine: report the test as skipped rather than hide it.
    add_test(NAME interop.numpy_roundtrip COMMAND ${CMAKE_COMMAND} -E echo "python3 not found: skipped")
    set_tests_properties(interop.numpy_roundtrip PROPERTIES SKIP_REGULAR_EXPRESSION "skipped")
  endif()
endif()
