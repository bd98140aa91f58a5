# Fails when the dlopen host's binary names libpidail among its needed libraries.
execute_process(COMMAND readelf -d ${BINARY} OUTPUT_VARIABLE dynamic RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "readelf -d ${BINARY} failed")
endif()
if(dynamic MATCHES "libpidail")
  message(FATAL_ERROR "${BINARY} links libpidail at build time:\n${dynamic}")
endif()
message(STATUS "no libpidail among the needed libraries of ${BINARY}")
