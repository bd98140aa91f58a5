# Installs the build tree into a scratch prefix, then builds and runs a host
# program against it twice: through find_package(pidail CONFIG) and through
# pkg-config with pidail.pc.
#   cmake -DBUILD_DIR=... -DWORK_DIR=... -DSOURCE_DIR=... -DC_COMPILER=... -P check_install.cmake
set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
file(GLOB_RECURSE pcs ${prefix}/*/pidail.pc)
file(GLOB_RECURSE libs ${prefix}/*/libpidail.so)
list(LENGTH pcs n_pc)
list(LENGTH libs n_lib)
if(NOT n_pc EQUAL 1 OR NOT n_lib EQUAL 1)
  message(FATAL_ERROR "expected one pidail.pc and one libpidail.so under ${prefix}, found: ${pcs} ${libs}")
endif()
get_filename_component(libdir ${libs} DIRECTORY)
get_filename_component(pcdir ${pcs} DIRECTORY)

# find_package(pidail CONFIG) gives pidail::pidail
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/consumer -B ${WORK_DIR}/cmake-consumer -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_C_COMPILER=${C_COMPILER})
run(${CMAKE_COMMAND} --build ${WORK_DIR}/cmake-consumer)
run(${CMAKE_COMMAND} -E env LD_LIBRARY_PATH=${libdir} ${WORK_DIR}/cmake-consumer/consumer)
message(STATUS "find_package: ${run_output}")

# pkg-config --cflags --libs pidail
run(${CMAKE_COMMAND} -E env PKG_CONFIG_PATH=${pcdir} pkg-config --cflags --libs pidail)
string(STRIP "${run_output}" flags)
separate_arguments(flags UNIX_COMMAND "${flags}")
run(${C_COMPILER} -std=c99 -Wall -Wextra -pedantic -Werror ${SOURCE_DIR}/consumer/main.c ${flags}
    -o ${WORK_DIR}/pkg-consumer)
run(${CMAKE_COMMAND} -E env LD_LIBRARY_PATH=${libdir} ${WORK_DIR}/pkg-consumer)
message(STATUS "pkg-config: ${run_output}")
