# The ABI check: the shared library against the ABI of the last release
# (libpidail-0.2.0.xml, written by abidw from the v0.2.0 tag's library; see
# README.md here). Additions pass; an incompatible change (a function gone,
# a struct's layout or a signature changed) fails unless the SONAME changed
# too, which is how a release announces it. Needs abidiff (abigail-tools).
# The script's classification of abidiff's reports, which needs no abidiff.
add_test(NAME abi.check_classifies_reports COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_abi_test.py)
set_tests_properties(abi.check_classifies_reports PROPERTIES LABELS abi)
find_program(PIDAIL_ABIDIFF abidiff)
if(NOT PIDAIL_ABIDIFF)
  message(STATUS "abidiff not found (Debian: abigail-tools): the ABI check is not added")
  return()
endif()
add_test(NAME abi.compatible_with_0_2
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_abi.py
    ${CMAKE_CURRENT_SOURCE_DIR}/libpidail-0.2.0.xml $<TARGET_FILE:pidail> ${PROJECT_SOURCE_DIR}/include/pidail)
set_tests_properties(abi.compatible_with_0_2 PROPERTIES LABELS abi)
