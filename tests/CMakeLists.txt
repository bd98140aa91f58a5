# The test suite: GoogleTest for the internals (mirroring src/), plain C for
# the public API, replays of the fuzz corpus, and interoperability checks
# against numpy and h5py.
add_subdirectory(core)
add_subdirectory(data)
add_subdirectory(capi)
add_subdirectory(fuzz)
add_subdirectory(interop)
if(PIDAIL_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
