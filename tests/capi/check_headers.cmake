# Every public header compiles alone, as C99 and as C++17, with
# -Wall -Wextra -pedantic -Werror: for each header a translation unit that
# includes only that header is compiled by both compilers. Headers are globbed
# at test time, so a new header is covered without editing anything.
#
# The experimental tier's headers compile with PIDAIL_EXPERIMENTAL defined,
# and must refuse to compile without it (their #error says how to opt in).
#
#   cmake -DC_COMPILER=cc -DCXX_COMPILER=c++ -DINCLUDE_DIR=<repo>/include
#         -DWORK_DIR=<scratch dir> -P check_headers.cmake
cmake_policy(SET CMP0057 NEW)  # if(IN_LIST)
foreach(_var C_COMPILER CXX_COMPILER INCLUDE_DIR WORK_DIR)
  if(NOT DEFINED ${_var} OR "${${_var}}" STREQUAL "")
    message(FATAL_ERROR "check_headers.cmake: pass -D${_var}=...")
  endif()
endforeach()

file(GLOB_RECURSE _headers RELATIVE ${INCLUDE_DIR} ${INCLUDE_DIR}/pidail/*.h)
list(SORT _headers)
list(LENGTH _headers _count)
if(_count EQUAL 0)
  message(FATAL_ERROR "no public headers found under ${INCLUDE_DIR}/pidail")
endif()

file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

set(_common -Wall -Wextra -pedantic -Werror -I${INCLUDE_DIR})
set(_experimental pidail/experiment.h)
set(_failures "")
set(_passed 0)
foreach(_header IN LISTS _headers)
  string(MAKE_C_IDENTIFIER "${_header}" _stem)
  foreach(_lang c cxx)
    if(_lang STREQUAL "c")
      set(_compiler ${C_COMPILER})
      set(_flags -x c -std=c99 -Wstrict-prototypes)
      set(_src ${WORK_DIR}/${_stem}.c)
    else()
      set(_compiler ${CXX_COMPILER})
      set(_flags -x c++ -std=c++17)
      set(_src ${WORK_DIR}/${_stem}.cpp)
    endif()
    set(_opt_in "")
    if(_header IN_LIST _experimental)
      file(WRITE ${_src} "#include \"${_header}\"\n")
      execute_process(
        COMMAND ${_compiler} ${_flags} ${_common} -c ${_src} -o ${_src}.o
        RESULT_VARIABLE _rc
        OUTPUT_VARIABLE _out
        ERROR_VARIABLE _out)
      if(_rc EQUAL 0 OR NOT _out MATCHES "define PIDAIL_EXPERIMENTAL")
        string(APPEND _failures "\n==== ${_header} compiles as ${_lang} without PIDAIL_EXPERIMENTAL, or fails saying something else\n${_out}")
      endif()
      set(_opt_in "#define PIDAIL_EXPERIMENTAL\n")
    endif()
    file(WRITE ${_src} "${_opt_in}#include \"${_header}\"\n")
    execute_process(
      COMMAND ${_compiler} ${_flags} ${_common} -c ${_src} -o ${_src}.o
      RESULT_VARIABLE _rc
      OUTPUT_VARIABLE _out
      ERROR_VARIABLE _out)
    if(_rc EQUAL 0)
      math(EXPR _passed "${_passed} + 1")
    else()
      string(JOIN " " _command ${_compiler} ${_flags} ${_common} -c ${_src})
      string(APPEND _failures "\n==== ${_header} does not compile alone as ${_lang}\n$ ${_command}\n${_out}")
    endif()
  endforeach()
endforeach()

if(NOT _failures STREQUAL "")
  message(FATAL_ERROR "public headers that fail to compile alone:${_failures}")
endif()
string(JOIN ", " _list ${_headers})
message(STATUS "${_count} headers compile alone as C99 and C++17 (${_passed} compilations): ${_list}")
