# Install rules, the CMake package (find_package(pidail CONFIG) gives
# pidail::pidail) and pidail.pc for pkg-config users (the Rust build script).
include(CMakePackageConfigHelpers)

install(TARGETS pidail EXPORT pidailTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS pidail_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The plotting scripts `pidail experiment` and `pidail demo` run (found there
# when the program is not run from a build tree).
install(PROGRAMS scripts/plot_experiment.py scripts/plot_sweep.py scripts/plot_learning_curves.py
  DESTINATION ${CMAKE_INSTALL_DATADIR}/pidail)
install(DIRECTORY include/pidail DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")

install(EXPORT pidailTargets NAMESPACE pidail:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pidail)
configure_package_config_file(cmake/pidailConfig.cmake.in
  ${PROJECT_BINARY_DIR}/pidailConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pidail)
# Before 1.0 a new minor version may break the ABI, so only the same minor matches.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/pidailConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/pidailConfig.cmake ${PROJECT_BINARY_DIR}/pidailConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pidail)

file(RELATIVE_PATH PIDAIL_PC_TO_PREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
configure_file(cmake/pidail.pc.in ${PROJECT_BINARY_DIR}/pidail.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/pidail.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
