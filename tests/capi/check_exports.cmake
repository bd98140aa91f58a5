# libpidail.so exports the C API and nothing else: every symbol that
# `nm -D --defined-only` lists must start with pidail_, and there must be some.
#
#   cmake -DLIBRARY=<path to libpidail.so> -DNM=<nm> -P check_exports.cmake
foreach(_var LIBRARY NM)
  if(NOT DEFINED ${_var} OR "${${_var}}" STREQUAL "")
    message(FATAL_ERROR "check_exports.cmake: pass -D${_var}=...")
  endif()
endforeach()
if(NOT EXISTS ${LIBRARY})
  message(FATAL_ERROR "no library at ${LIBRARY}")
endif()

execute_process(
  COMMAND ${NM} -D --defined-only ${LIBRARY}
  RESULT_VARIABLE _rc
  OUTPUT_VARIABLE _out
  ERROR_VARIABLE _err)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "${NM} -D --defined-only ${LIBRARY} failed (${_rc}):\n${_err}")
endif()

string(REPLACE "\n" ";" _lines "${_out}")
set(_exported "")
set(_foreign "")
foreach(_line IN LISTS _lines)
  string(STRIP "${_line}" _line)
  if(_line STREQUAL "")
    continue()
  endif()
  # "<address> <type> <name>[@version]"; the name is the last field.
  string(REGEX MATCH "[^ \t]+$" _name "${_line}")
  # Version-script nodes appear as absolute (A) symbols named after the node.
  string(REGEX MATCH "^[0-9a-fA-F]+[ \t]+A[ \t]" _is_version_node "${_line}")
  string(REGEX REPLACE "@.*$" "" _bare "${_name}")
  if(_bare MATCHES "^pidail_")
    list(APPEND _exported ${_bare})
  elseif(_is_version_node AND _bare MATCHES "^PIDAIL_")
    # a named version node of our own version script
  else()
    list(APPEND _foreign "${_line}")
  endif()
endforeach()

list(LENGTH _exported _n)
if(_n EQUAL 0)
  message(FATAL_ERROR "${LIBRARY} exports no pidail_* symbols at all; nm printed:\n${_out}${_err}")
endif()
if(_foreign)
  string(JOIN "\n  " _report ${_foreign})
  message(FATAL_ERROR "${LIBRARY} exports symbols outside the pidail_ namespace:\n  ${_report}")
endif()
string(JOIN " " _names ${_exported})
message(STATUS "${LIBRARY} exports ${_n} symbols, all pidail_*: ${_names}")
