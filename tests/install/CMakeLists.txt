# The install rules, the CMake package and pidail.pc, checked by building a
# host program against a scratch installation. Not in sanitizer builds: an
# instrumented libpidail.so cannot be loaded by the plain host program, and
# the release build checks the same rules.
if(NOT PIDAIL_SANITIZE)
  add_test(NAME install.find_package_and_pkg_config
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/scratch
            -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DC_COMPILER=${CMAKE_C_COMPILER}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)
  # The Rust binding's pkg-config test builds against this installation.
  set_tests_properties(install.find_package_and_pkg_config PROPERTIES FIXTURES_SETUP pidail_installed)
endif()
