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

# A saved policy crosses to numpy, which recomputes its actions. The script
# loads libpidail.so into Python through ctypes, which a sanitizer build's
# runtime does not allow, so the sanitizer build leaves it to the others.
if(TARGET clone_expert AND PIDAIL_PYTHON AND NOT PIDAIL_SANITIZE)
  add_test(NAME interop.policy_numpy
    COMMAND ${PIDAIL_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/policy_numpy.py
            --example $<TARGET_FILE:clone_expert> --lib $<TARGET_FILE:pidail> --workdir ${CMAKE_CURRENT_BINARY_DIR}/policy)
endif()

# The same for a SAC policy: numpy recomputes the tanh-squashed actions.
if(TARGET train_sac AND PIDAIL_PYTHON AND NOT PIDAIL_SANITIZE)
  add_test(NAME interop.sac_policy_numpy
    COMMAND ${PIDAIL_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/sac_policy_numpy.py
            --example $<TARGET_FILE:train_sac> --lib $<TARGET_FILE:pidail> --workdir ${CMAKE_CURRENT_BINARY_DIR}/sac-policy)
endif()
